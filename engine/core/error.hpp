#pragma once
// Errors that reach the user. Every message names the file (or option) and the field that
// is wrong, so a student can fix the input without reading the engine.
#include <stdexcept>
#include <string>

namespace tessera {

// Bad input: a malformed scene, an option out of range, an unwritable directory.
// The CLI prints what() and exits with status 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Warnings go to stderr with a common prefix; they never stop a render.
void warn(const std::string& message);

// Turns warnings off (the fuzzer, whose inputs are nearly all bad) or back on.
void set_warnings_enabled(bool enabled);

}  // namespace tessera
