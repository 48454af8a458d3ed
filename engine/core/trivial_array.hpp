#pragma once
// An array of trivially copyable values in one malloc'd buffer that grows by extend(n): n
// values left for the caller to write, where std::vector's resize() zeroes them first and
// insert() calls memmove for each short range. The rasterizer's set-up blocks append three
// corners' varyings per triangle, a few floats each, a million times a frame.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace tessera {

template <class T>
class TrivialArray {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
    TrivialArray() = default;
    TrivialArray(const TrivialArray&) = delete;
    TrivialArray& operator=(const TrivialArray&) = delete;
    TrivialArray(TrivialArray&& o) noexcept { swap(o); }
    TrivialArray& operator=(TrivialArray&& o) noexcept {
        TrivialArray gone(std::move(*this));
        swap(o);
        return *this;
    }
    ~TrivialArray() { std::free(data_); }

    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }

    void reserve(std::size_t n) {
        if (n > capacity_) reallocate(n);
    }
    // Appends n values left uninitialised, within the capacity (reserve first); returns the first.
    T* extend(std::size_t n) {
        T* at = data_ + size_;
        size_ += n;
        return at;
    }
    void push_back(const T& v) { *extend(1) = v; }
    void clear() { size_ = 0; }
    void truncate(std::size_t n) { size_ = n < size_ ? n : size_; }  // keeps the first n (capacity unchanged)
    void assign(const T* first, const T* last) {
        size_ = 0;
        reserve(static_cast<std::size_t>(last - first));
        if (first != last) std::memcpy(extend(static_cast<std::size_t>(last - first)), first, static_cast<std::size_t>(last - first) * sizeof(T));
    }
private:
    void reallocate(std::size_t n) {
        void* p = std::realloc(data_, n * sizeof(T));
        if (!p) throw std::bad_alloc();
        data_ = static_cast<T*>(p), capacity_ = n;
    }
    void swap(TrivialArray& o) noexcept {
        std::swap(data_, o.data_);
        std::swap(size_, o.size_);
        std::swap(capacity_, o.capacity_);
    }

    T* data_ = nullptr;
    std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace tessera
