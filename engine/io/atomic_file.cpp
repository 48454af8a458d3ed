#include "io/atomic_file.hpp"

#include <fstream>
#include <unistd.h>

#include "core/error.hpp"

namespace tessera::io {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::function<void(const std::string&)>& write) {
    // Built by appending: GCC 12 warns falsely on `"." + std::string` (GCC bug 105329).
    std::string name(".");
    name.append(path.filename().string()).append(".").append(std::to_string(::getpid())).append(".tmp");
    const fs::path tmp = path.parent_path() / name;
    try {
        write(tmp.string());
        std::error_code ec;
        fs::rename(tmp, path, ec);
        if (ec) throw InputError(path.string() + ": cannot rename into place: " + ec.message());
    } catch (...) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw;
    }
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
