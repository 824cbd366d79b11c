// The nucleosome template from a file (st_io_files): the memory reader on
// the file's bytes, named by its path.
#include "core/io/files.hpp"
#include "core/io/template_reader.hpp"

namespace st::io {

molecule::NucleosomeTemplate read_template(const std::string& path) {
    const std::string text = read_file(path);
    return read_template(text.data(), text.size(), path);
}

}  // namespace st::io
