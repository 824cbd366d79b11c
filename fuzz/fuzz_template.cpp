// libFuzzer target: the nucleosome template reader (gemmi; PDB, mmCIF or
// mmJSON bytes in memory) must either build a template or throw InputError.
// The name has no extension, so the content decides the format; the seeds are
// plain structure files (tests/data/pdb).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/error.hpp"
#include "core/io/template_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const auto t = st::io::read_template(reinterpret_cast<const char*>(data), size, "fuzz");
        // An accepted template is usable: two strands, atoms in their nucleotides.
        if (t.nucleotides.empty() || !std::isfinite(t.radius)) __builtin_trap();
        for (const auto& n : t.nucleotides)
            if (n.atom_begin >= n.atom_end || n.atom_end > t.dna_atoms.size()) __builtin_trap();
    } catch (const st::io::InputError&) {
    }
    return 0;
}
