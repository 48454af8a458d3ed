#pragma once
// A frame's memory, counted before it is allocated. Each stage reserves what it is about to
// allocate (a buffer, the shaded vertices, the set-up triangles, the tiles' bins), exactly,
// from the sizes it is about to use, and releases it when it frees it; the ledger refuses a
// reservation that would take what is live past the budget, so a frame too large for the
// machine stops with a clear error before it allocates, not with the kernel's out-of-memory
// kill. Its peak is the frame's memory estimate (frame.json's memory_estimate_bytes), which
// tests/memory checks against the heap bytes the frame really holds at its peak.
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace tessera {

class MemoryLedger {
public:
    MemoryLedger() = default;
    MemoryLedger(const MemoryLedger&) = delete;
    MemoryLedger& operator=(const MemoryLedger&) = delete;
    // `owner` names the frame in the refusal (the scene's file); `hint` says what to change.
    void set_budget(std::uint64_t budget, std::string owner, std::string hint);

    // Counts `bytes` about to be allocated for `what`; throws InputError, allocating nothing,
    // if the live total would then pass the budget. Safe to call from several threads (the
    // front end's workers reserve each block of set-up triangles as they make it); the peak
    // is the same whatever their order as long as nothing is released meanwhile.
    void reserve(std::uint64_t bytes, const std::string& what);
    void release(std::uint64_t bytes);

    std::uint64_t live() const;
    std::uint64_t peak() const;
    std::uint64_t budget() const { return budget_; }
    // Every reservation, in order; reservations for the same `what` are summed into its first.
    std::vector<std::pair<std::string, std::uint64_t>> entries() const;

private:
    mutable std::mutex mutex_;
    std::uint64_t budget_ = UINT64_MAX;
    std::string owner_, hint_;
    std::uint64_t live_ = 0, peak_ = 0;
    std::vector<std::pair<std::string, std::uint64_t>> entries_;
};

// A reservation released when it goes out of scope (the memory it counts is freed with it).
class Reservation {
public:
    Reservation() = default;
    explicit Reservation(MemoryLedger* ledger) : ledger_(ledger) {}
    Reservation(MemoryLedger* ledger, std::uint64_t bytes, const std::string& what) : ledger_(ledger) { add(bytes, what); }
    Reservation(const Reservation&) = delete;
    Reservation& operator=(const Reservation&) = delete;
    ~Reservation() {
        if (ledger_) ledger_->release(bytes_);
    }
    void add(std::uint64_t bytes, const std::string& what) {
        if (!ledger_) return;
        ledger_->reserve(bytes, what);
        bytes_ += bytes;
    }
    void release(std::uint64_t bytes) {
        bytes = bytes < bytes_ ? bytes : bytes_;
        if (ledger_) ledger_->release(bytes);
        bytes_ -= bytes;
    }
    // Takes over what `other` holds (of the same ledger), to be released with this one.
    void absorb(Reservation& other) {
        bytes_ += other.bytes_;
        other.bytes_ = 0;
    }

private:
    MemoryLedger* ledger_ = nullptr;
    std::uint64_t bytes_ = 0;
};

// An upper bound of the heap bytes that one allocation of `bytes` takes, as the heap counts
// them (glibc: a 16-byte-aligned chunk with an 8-byte header; an mmap'd chunk, which a request
// of 128 KiB or more may get, rounded up to 4 KiB pages). For reservations of many separate
// allocations, whose rounding adds up.
constexpr std::uint64_t heap_bytes(std::uint64_t bytes) {
    const std::uint64_t granule = bytes >= (std::uint64_t{128} << 10) ? 4096 : 16;
    return (bytes + 24 + granule - 1) / granule * granule;
}

}  // namespace tessera
