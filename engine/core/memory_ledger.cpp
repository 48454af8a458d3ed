#include "core/memory_ledger.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace tessera {

void MemoryLedger::reserve(std::uint64_t bytes, const std::string& what) {
    // (Compared as a subtraction: live_ + bytes can wrap for a count from a hostile file.)
    if (bytes > budget_ || live_ > budget_ - bytes) {
        const double mib = (static_cast<double>(live_) + static_cast<double>(bytes)) / (1024.0 * 1024.0);
        throw InputError(owner_ + ": this frame needs an estimated " + std::to_string(static_cast<std::uint64_t>(mib)) + " MiB (at " +
                         what + "), more than the memory budget of " + std::to_string(budget_ >> 20) + " MiB (" + hint_ + ")");
    }
    live_ += bytes;
    peak_ = std::max(peak_, live_);
    entries_.emplace_back(what, bytes);
}

void MemoryLedger::release(std::uint64_t bytes) { live_ -= std::min(bytes, live_); }

}  // namespace tessera
