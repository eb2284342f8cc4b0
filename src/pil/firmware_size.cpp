#include <elf.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "seaforce/pil/pil_run.hpp"

namespace seaforce::pil {

FirmwareSize firmware_size(const std::filesystem::path& elf) {
  std::ifstream in(elf, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Elf32_Ehdr header{};
  if (bytes.size() < sizeof header) throw PilError("pil: " + elf.string() + " is not an ELF file");
  std::memcpy(&header, bytes.data(), sizeof header);
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 || header.e_ident[EI_CLASS] != ELFCLASS32 ||
      header.e_ident[EI_DATA] != ELFDATA2LSB || header.e_machine != EM_ARM) {
    throw PilError("pil: " + elf.string() + " is not a 32-bit little-endian ARM ELF file");
  }
  const std::uint64_t table_end =
      std::uint64_t{header.e_shoff} + std::uint64_t{header.e_shnum} * sizeof(Elf32_Shdr);
  if (header.e_shentsize != sizeof(Elf32_Shdr) || table_end > bytes.size() ||
      header.e_shstrndx >= header.e_shnum) {
    throw PilError("pil: " + elf.string() + " has a damaged section table");
  }
  std::vector<Elf32_Shdr> sections(header.e_shnum);
  std::memcpy(sections.data(), bytes.data() + header.e_shoff, sections.size() * sizeof(Elf32_Shdr));
  const Elf32_Shdr& names = sections[header.e_shstrndx];
  FirmwareSize size;
  for (const Elf32_Shdr& s : sections) {
    if (!(s.sh_flags & SHF_ALLOC)) continue;
    // What is loaded lives in flash (the initial values of .data too); what is writable needs
    // RAM, zeroed (.bss) and reserved (.stack) data included.
    if (s.sh_type != SHT_NOBITS) size.flash_bytes += s.sh_size;
    if (s.sh_flags & SHF_WRITE) size.ram_bytes += s.sh_size;
    if (names.sh_offset + s.sh_name < bytes.size() &&
        std::strcmp(bytes.data() + names.sh_offset + s.sh_name, ".stack") == 0) {
      size.stack_bytes = s.sh_size;
    }
  }
  return size;
}

}  // namespace seaforce::pil
