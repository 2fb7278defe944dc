#include "core/error.h"

#include <cstdio>
#include <cstdlib>

namespace tandem {

void panic(const std::string& message, SourceLocation where) {
  std::fprintf(stderr, "tandem: internal error at %s:%u (%s): %s\n", where.file_name(),
               static_cast<unsigned>(where.line()), where.function_name(), message.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace tandem
