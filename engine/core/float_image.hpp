#pragma once
// An image of any number of float channels, interleaved, row-major, top row first: what an
// EXR holds when nothing says which buffer it is (a lab's expected images, a grader's output).
#include <cstddef>
#include <vector>

namespace tessera {

struct FloatImage {
    int width = 0, height = 0, channels = 0;
    std::vector<float> data;
    std::size_t index(int x, int y, int c = 0) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                   static_cast<std::size_t>(channels) + static_cast<std::size_t>(c);
    }
    float at(int x, int y, int c = 0) const { return data[index(x, y, c)]; }
};

}  // namespace tessera
