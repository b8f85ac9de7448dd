#include "core/elf_symbols.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

template <typename T>
bool readAt(const std::vector<char>& bytes, std::size_t offset, T& out) {
  if (offset > bytes.size() || bytes.size() - offset < sizeof(T)) return false;
  std::memcpy(&out, bytes.data() + offset, sizeof(T));
  return true;
}

template <typename Ehdr, typename Shdr, typename Sym>
void readExports(const std::vector<char>& bytes, ElfExports& out) {
  Ehdr header;
  if (!readAt(bytes, 0, header)) return;
  out.is_shared_object = header.e_type == ET_DYN;
  for (std::size_t i = 0; i < header.e_shnum; ++i) {
    Shdr section;
    if (!readAt(bytes, header.e_shoff + i * sizeof(Shdr), section)) return;
    if (section.sh_type != SHT_DYNSYM) continue;
    Shdr strings;
    if (!readAt(bytes, header.e_shoff + section.sh_link * sizeof(Shdr), strings)) return;
    const std::size_t count = section.sh_entsize ? section.sh_size / section.sh_entsize : 0;
    for (std::size_t k = 0; k < count; ++k) {
      Sym symbol;
      if (!readAt(bytes, section.sh_offset + k * section.sh_entsize, symbol)) return;
      const int binding = ELF64_ST_BIND(symbol.st_info);
      const int visibility = ELF64_ST_VISIBILITY(symbol.st_other);
      const bool exported = symbol.st_shndx != SHN_UNDEF &&
                            (binding == STB_GLOBAL || binding == STB_WEAK) &&
                            (visibility == STV_DEFAULT || visibility == STV_PROTECTED);
      if (!exported || symbol.st_name >= strings.sh_size) continue;
      const char* name = bytes.data() + strings.sh_offset + symbol.st_name;
      const std::size_t room = bytes.size() - (strings.sh_offset + symbol.st_name);
      out.symbols.emplace_back(name, strnlen(name, room));
    }
  }
}

}  // namespace

ElfExports readElfExports(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the file");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  ElfExports out;
  if (bytes.size() < EI_NIDENT || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0) return out;
  out.is_elf = true;
  if (bytes[EI_CLASS] == ELFCLASS64)
    readExports<Elf64_Ehdr, Elf64_Shdr, Elf64_Sym>(bytes, out);
  else if (bytes[EI_CLASS] == ELFCLASS32)
    readExports<Elf32_Ehdr, Elf32_Shdr, Elf32_Sym>(bytes, out);
  return out;
}

}  // namespace skillforge::kernel
