#include "elf_exports.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace conformance {

std::vector<std::string> exported_symbols(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < sizeof(Elf64_Ehdr) || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0 ||
        bytes[EI_CLASS] != ELFCLASS64)
        throw std::runtime_error("'" + path + "' is not a 64-bit ELF file");
    Elf64_Ehdr eh;
    std::memcpy(&eh, bytes.data(), sizeof eh);
    auto section = [&](size_t i) {
        Elf64_Shdr sh;
        if (eh.e_shoff + (i + 1) * sizeof sh > bytes.size()) throw std::runtime_error("truncated ELF section table");
        std::memcpy(&sh, bytes.data() + eh.e_shoff + i * sizeof sh, sizeof sh);
        return sh;
    };
    std::vector<std::string> out;
    for (size_t i = 0; i < eh.e_shnum; ++i) {
        const Elf64_Shdr dynsym = section(i);
        if (dynsym.sh_type != SHT_DYNSYM) continue;
        const Elf64_Shdr strtab = section(dynsym.sh_link);
        const size_t count = dynsym.sh_size / sizeof(Elf64_Sym);
        for (size_t s = 0; s < count; ++s) {
            Elf64_Sym sym;
            std::memcpy(&sym, bytes.data() + dynsym.sh_offset + s * sizeof sym, sizeof sym);
            const unsigned bind = ELF64_ST_BIND(sym.st_info);
            const unsigned type = ELF64_ST_TYPE(sym.st_info);
            if (sym.st_shndx == SHN_UNDEF || (bind != STB_GLOBAL && bind != STB_WEAK)) continue;
            if (ELF64_ST_VISIBILITY(sym.st_other) != STV_DEFAULT) continue;
            if (type == STT_SECTION || type == STT_FILE) continue;
            const std::string name = bytes.data() + strtab.sh_offset + sym.st_name;
            if (name == "_init" || name == "_fini") continue;
            out.push_back(name);
        }
    }
    return out;
}

}  // namespace conformance
