#include "core/memory_ledger.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace tessera {

void MemoryLedger::set_budget(std::uint64_t budget, std::string owner, std::string hint) {
    const std::lock_guard lock(mutex_);
    budget_ = budget, owner_ = std::move(owner), hint_ = std::move(hint);
}

void MemoryLedger::reserve(std::uint64_t bytes, const std::string& what) {
    const std::lock_guard lock(mutex_);
    // (Compared as a subtraction: live_ + bytes can wrap for a count from a hostile file.)
    if (bytes > budget_ || live_ > budget_ - bytes) {
        const double mib = (static_cast<double>(live_) + static_cast<double>(bytes)) / (1024.0 * 1024.0);
        throw InputError(owner_ + ": this frame needs an estimated " + std::to_string(static_cast<std::uint64_t>(mib)) + " MiB (at " +
                         what + "), more than the memory budget of " + std::to_string(budget_ >> 20) + " MiB (" + hint_ + ")");
    }
    live_ += bytes;
    peak_ = std::max(peak_, live_);
    const auto same = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == what; });
    if (same != entries_.end()) same->second += bytes;
    else entries_.emplace_back(what, bytes);
}

void MemoryLedger::release(std::uint64_t bytes) {
    const std::lock_guard lock(mutex_);
    live_ -= std::min(bytes, live_);
}

std::uint64_t MemoryLedger::live() const {
    const std::lock_guard lock(mutex_);
    return live_;
}

std::uint64_t MemoryLedger::peak() const {
    const std::lock_guard lock(mutex_);
    return peak_;
}

std::vector<std::pair<std::string, std::uint64_t>> MemoryLedger::entries() const {
    const std::lock_guard lock(mutex_);
    return entries_;
}

}  // namespace tessera
