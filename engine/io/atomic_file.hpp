#pragma once
// Atomic output: every file is written under a temporary name in the same directory and
// renamed into place (rename(2) is atomic within a file system), so a reader, or a render
// that is interrupted, never sees a half-written file.
#include <filesystem>
#include <functional>
#include <string>

namespace tessera::io {

// Calls write(tmp_path) and renames tmp_path to `path`. On any failure the temporary file
// is removed and InputError (naming `path`) is thrown.
void write_atomically(const std::filesystem::path& path, const std::function<void(const std::string&)>& write);

void write_text_atomically(const std::filesystem::path& path, const std::string& text);

// Creates the directory if needed and checks that it is writable; throws InputError.
void prepare_output_directory(const std::filesystem::path& dir);

// Installs SIGINT/SIGTERM/SIGHUP handlers that remove the temporary file being written, if
// any, then end the process with the signal's default action (so an interrupted render
// leaves no partial file, and the shell sees "killed by SIGINT").
void remove_temporaries_on_signal();

}  // namespace tessera::io
