// The exported symbols of a shared object, read from its file without loading it.
//
// Boost.DLL's library_info reads .symtab, which a stripped library no longer has; the dynamic
// symbol table (.dynsym) is what the loader itself uses and survives stripping.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace skillforge::kernel {

struct ElfExports {
  bool is_elf = false;            // false: not an ELF file at all
  bool is_shared_object = false;  // ET_DYN
  std::vector<std::string> symbols;  // defined, global or weak, default or protected visibility
};

// Throws InputError when the file cannot be read.
ElfExports readElfExports(const std::filesystem::path& file);

}  // namespace skillforge::kernel
