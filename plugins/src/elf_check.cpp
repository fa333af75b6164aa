#include "elf_check.hpp"

#include <elf.h>
#include <link.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace ntrailer {
namespace {

using Ehdr = ElfW(Ehdr);
using Phdr = ElfW(Phdr);
constexpr unsigned char kClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kData = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;

/// True if [offset, offset + count·size) lies inside a file of `file_size` bytes (no overflow).
bool inside(std::uint64_t offset, std::uint64_t count, std::uint64_t size, std::uint64_t file_size) {
  if (offset > file_size) return false;
  if (size != 0 && count > (file_size - offset) / size) return false;
  return true;
}

std::string bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }

std::string header_problem(const Ehdr& h, std::uint64_t size) {
  if (h.e_ident[EI_CLASS] != kClass || h.e_ident[EI_DATA] != kData)
    return "an ELF file of another machine class or byte order";
  if (h.e_type != ET_DYN) return "not a shared library (ELF type " + std::to_string(h.e_type) + ")";
  if (h.e_phnum > 0 && h.e_phentsize != sizeof(Phdr)) return "corrupt ELF header (program header size)";
  if (!inside(h.e_phoff, h.e_phnum, h.e_phentsize, size))
    return "truncated or corrupt: the program headers end beyond the file's " + bytes(size);
  if (h.e_shnum > 0 && h.e_shentsize != sizeof(ElfW(Shdr))) return "corrupt ELF header (section header size)";
  if (!inside(h.e_shoff, h.e_shnum, h.e_shentsize, size))
    return "truncated or corrupt: the section header table ends beyond the file's " + bytes(size);
  return "";
}

}  // namespace

std::string elf_problem(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec) return "cannot read: " + ec.message();
  if (!std::filesystem::is_regular_file(status)) return "not a regular file";
  const std::uint64_t size = std::filesystem::file_size(file, ec);
  if (ec) return "cannot read: " + ec.message();
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot open for reading";
  Ehdr h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (in.gcount() >= SELFMAG && std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) return "not an ELF file (no ELF magic)";
  if (size < sizeof h || in.gcount() != sizeof h)
    return "truncated: " + bytes(size) + ", smaller than an ELF header (" + bytes(sizeof h) + ")";
  if (std::string why = header_problem(h, size); !why.empty()) return why;
  std::vector<Phdr> ph(h.e_phnum);
  in.seekg(static_cast<std::streamoff>(h.e_phoff));
  if (!in.read(reinterpret_cast<char*>(ph.data()), static_cast<std::streamsize>(ph.size() * sizeof(Phdr))))
    return "cannot read the program headers";
  for (const Phdr& p : ph)
    if (p.p_type == PT_LOAD && !inside(p.p_offset, 1, p.p_filesz, size))
      return "truncated: a loadable segment ends at byte " + std::to_string(p.p_offset + p.p_filesz) +
             ", beyond the file's " + bytes(size);
  return "";
}

}  // namespace ntrailer
