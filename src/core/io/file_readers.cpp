// The path-based readers (st_io_files): each reads or maps the file and hands
// the bytes to the memory reader in st_core, naming the file in errors.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/error.hpp"
#include "core/io/files.hpp"
#include "core/io/formats.hpp"
#include "core/io/gss.hpp"
#include "core/io/native.hpp"
#include "core/io/native_format.hpp"
#include "core/io/tdg.hpp"
#include "core/io/text.hpp"

namespace st::io {

namespace {

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

// The file is mapped and the genome's arrays are views of its sections
// (st::Array): a 600 MB genome loads without fresh pages, which cost more
// than the reading itself on a virtual machine, and its pages stay shared
// with the page cache. The file must not be changed in place while the
// genome lives; ScaleTrotter writes through a temporary file and a rename,
// which leaves a mapping intact. A file that cannot be mapped (a pipe, a
// special file) is read with pread instead, on two threads.
Genome read_native(const std::string& path) {
    const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (f.fd < 0) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat sb {};
    if (::fstat(f.fd, &sb) != 0) throw InputError(path, 0, std::string("cannot stat: ") + std::strerror(errno));
    native_layout::Source src;
    src.size = static_cast<uint64_t>(sb.st_size);
    src.read = [&path, fd = f.fd](void* dst, uint64_t offset, uint64_t size) {
        auto* p = static_cast<char*>(dst);
        while (size > 0) {
            const ssize_t r = ::pread(fd, p, size > (1u << 30) ? (1u << 30) : size, static_cast<off_t>(offset));
            if (r <= 0) throw InputError::at_byte(path, offset, "file is truncated");
            p += r;
            size -= static_cast<uint64_t>(r);
            offset += static_cast<uint64_t>(r);
        }
    };
    if (S_ISREG(sb.st_mode) && src.size > 0) {
        void* m = ::mmap(nullptr, src.size, PROT_READ, MAP_PRIVATE, f.fd, 0);
        if (m != MAP_FAILED) {
            const size_t n = src.size;
            src.keep = std::shared_ptr<const void>(m, [n](const void* p) { ::munmap(const_cast<void*>(p), n); });
            src.mapped = static_cast<const uint8_t*>(m);
            src.read = [base = src.mapped](void* dst, uint64_t offset, uint64_t size) {
                if (size) std::memcpy(dst, base + offset, size);
            };
        }
    }
    return native_layout::read_native(src, path);
}

bool looks_native(const std::string& path) {
    uint8_t m[8] = {};
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    const size_t n = std::fread(m, 1, 8, f);
    std::fclose(f);
    return looks_native(std::span<const uint8_t>(m, n));
}

Genome read_gss(const std::string& path, const ImportOptions& o, ImportReport& report) {
    const std::string text = read_file(path);
    return parse_gss(text, path, o, report);
}

Genome read_3dg(const std::string& path, const ImportOptions& o, const TdgOptions& t, ImportReport& report) {
    const std::string text = read_file(path);
    return parse_3dg(text, path, o, t, report);
}

Genome load_genome(const std::string& path, std::optional<Format> format, const LoadOptions& o,
                   ImportReport& report) {
    if (!format) {
        if (looks_native(path)) format = Format::Native;
        else format = format_from_extension(path);
    }
    if (!format) {
        // No extension to go by: the content decides.
        const MappedFile f(path);
        format = format_from_content(f.bytes());
        if (!format)
            throw InputError(path, 0, "unknown format: not a genome file ScaleTrotter reads (" + format_list() +
                                          "); name its format with --format");
        return load_genome_from_memory(f.bytes(), path, format, o, report);
    }
    switch (*format) {
        case Format::Native: return read_native(path);
        case Format::Gss: return read_gss(path, o.import, report);
        case Format::Tdg: return read_3dg(path, o.import, o.tdg, report);
        default: break;
    }
    // The other readers work on bytes: the file mapped.
    const MappedFile f(path);
    return load_genome_from_memory(f.bytes(), path, format, o, report);
}

}  // namespace st::io
