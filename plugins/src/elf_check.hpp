// Checks a file before it is handed to dlopen: mapping a truncated or corrupt library can crash the
// process (SIGBUS inside the loader) instead of failing with a message.
#pragma once

#include <filesystem>
#include <string>

namespace ntrailer {

/// Empty if `file` looks like a loadable shared library of this machine: a regular file, ELF
/// magic, this machine's class and byte order, an ELF header that fits, and program headers,
/// loadable segments and the section header table inside the file. Else the reason.
std::string elf_problem(const std::filesystem::path& file);

}  // namespace ntrailer
