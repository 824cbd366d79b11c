// The part of the template API that needs files (library st_io_files): a
// template read from a path. Declared in core/molecule/template.hpp; kept out
// of st_molecule so that it links without POSIX file calls.
#include "core/io/template_reader.hpp"
#include "core/molecule/template.hpp"

namespace st::molecule {

NucleosomeTemplate load_template(const std::string& path) { return io::read_template(path); }

}  // namespace st::molecule
