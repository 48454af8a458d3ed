#pragma once
// A 2D array of texels, row 0 at the top of the image (as every file Tessera writes).
// Pixel (x, y) covers [x, x+1) x [y, y+1) in window coordinates; its centre is (x+1/2, y+1/2).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tessera {

// std::allocator, except that a vector resized without a value default-initialises its
// elements (leaves a float indeterminate) instead of zeroing them: a full-screen buffer that a
// pass overwrites tile by tile, in parallel, need not first be cleared on one thread.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        std::allocator_traits<std::allocator<T>>::construct(static_cast<std::allocator<T>&>(*this), p, std::forward<Args>(args)...);
    }
};

// Asks an Image for storage whose texels the caller will write before anything reads them.
struct Uninitialized {};

template <class Texel>
class Image {
public:
    using Storage = std::vector<Texel, DefaultInitAllocator<Texel>>;

    Image() = default;
    Image(int width, int height, Texel fill = Texel{})
        : width_(width), height_(height), texels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}
    Image(int width, int height, Uninitialized) : width_(width), height_(height) {
        texels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    }

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return texels_.empty(); }
    std::size_t bytes() const { return texels_.size() * sizeof(Texel); }

    Texel& at(int x, int y) { return texels_[index(x, y)]; }
    const Texel& at(int x, int y) const { return texels_[index(x, y)]; }
    // Clamp-to-edge addressing, as GL_CLAMP_TO_EDGE.
    const Texel& clamped(int x, int y) const {
        x = x < 0 ? 0 : (x >= width_ ? width_ - 1 : x);
        y = y < 0 ? 0 : (y >= height_ ? height_ - 1 : y);
        return at(x, y);
    }

    Texel* data() { return texels_.data(); }
    const Texel* data() const { return texels_.data(); }
    const Storage& texels() const { return texels_; }

private:
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
    }
    int width_ = 0;
    int height_ = 0;
    Storage texels_;
};

using ImageR32F = Image<float>;
using ImageRG32F = Image<glm::vec2>;
using ImageRGB32F = Image<glm::vec3>;
using ImageRGBA32F = Image<glm::vec4>;
using ImageRGBA8 = Image<glm::u8vec4>;

}  // namespace tessera
