// The dynamic symbols an ELF shared object defines and exports (what `nm -D --defined-only`
// lists, minus the linker's _init/_fini), read from the file itself.
#pragma once

#include <string>
#include <vector>

namespace conformance {

// Throws std::runtime_error when the file is not a 64-bit ELF shared object.
std::vector<std::string> exported_symbols(const std::string& path);

}  // namespace conformance
