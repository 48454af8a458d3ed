#include "core/error.hpp"

#include <atomic>
#include <cstdio>

namespace tessera {

namespace {
std::atomic<bool> warnings_enabled{true};
}

void warn(const std::string& message) {
    if (warnings_enabled.load(std::memory_order_relaxed)) std::fprintf(stderr, "tessera: warning: %s\n", message.c_str());
}

void set_warnings_enabled(bool enabled) { warnings_enabled.store(enabled, std::memory_order_relaxed); }

}  // namespace tessera
