#include "io/atomic_file.hpp"

#include <atomic>
#include <csignal>
#include <cstring>
#include <fstream>

#include <unistd.h>

#include "core/error.hpp"

namespace tessera::io {

namespace fs = std::filesystem;

namespace {

// The temporary files being written, for the signal handler. Fixed storage and atomics
// only: a signal handler may call neither malloc nor locks (POSIX async-signal-safety).
constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
char slot_path[kSlots][kPathMax];
std::atomic<bool> slot_used[kSlots];

int register_temporary(const std::string& path) {
    if (path.size() >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        bool expected = false;
        if (slot_used[i].load() || !slot_used[i].compare_exchange_strong(expected, true)) continue;
        std::memcpy(slot_path[i], path.c_str(), path.size() + 1);
        std::atomic_signal_fence(std::memory_order_seq_cst);
        return i;
    }
    return -1;
}

void release_temporary(int slot) {
    if (slot >= 0) slot_used[slot].store(false);
}

extern "C" void on_fatal_signal(int sig) {
    for (int i = 0; i < kSlots; ++i)
        if (slot_used[i].load()) ::unlink(slot_path[i]);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

}  // namespace

void remove_temporaries_on_signal() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        // A signal ignored when we started (nohup, a background job of a script) stays ignored.
        if (::signal(sig, on_fatal_signal) == SIG_IGN) ::signal(sig, SIG_IGN);
    }
}

void write_atomically(const fs::path& path, const std::function<void(const std::string&)>& write) {
    // Built by appending: GCC 12 warns falsely on `"." + std::string` (GCC bug 105329).
    std::string name(".");
    name.append(path.filename().string()).append(".").append(std::to_string(::getpid())).append(".tmp");
    const fs::path tmp = path.parent_path() / name;
    const int slot = register_temporary(tmp.string());
    try {
        write(tmp.string());
        std::error_code ec;
        fs::rename(tmp, path, ec);
        if (ec) throw InputError(path.string() + ": cannot rename into place: " + ec.message());
    } catch (...) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        release_temporary(slot);
        throw;
    }
    release_temporary(slot);
}

void write_text_atomically(const fs::path& path, const std::string& text) {
    write_atomically(path, [&](const std::string& tmp) {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        if (!f) throw InputError(path.string() + ": cannot write");
    });
}

void prepare_output_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError("--out " + dir.string() + ": cannot create directory" + (ec ? ": " + ec.message() : ""));
    if (::access(dir.c_str(), W_OK) != 0) throw InputError("--out " + dir.string() + ": directory is not writable");
}

}  // namespace tessera::io
