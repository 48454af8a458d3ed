#pragma once
#include <cstdint>

namespace tessera::test {

// Bytes live on the heap now, and the most that were live at once since the last reset.
struct HeapCount {
    std::int64_t live = 0, peak = 0;
};
HeapCount heap_count();
void reset_heap_peak();  // the peak from now on: starts at what is live

}  // namespace tessera::test
