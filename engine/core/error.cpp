#include "core/error.hpp"

#include <cstdio>

namespace tessera {

void warn(const std::string& message) { std::fprintf(stderr, "tessera: warning: %s\n", message.c_str()); }

}  // namespace tessera
