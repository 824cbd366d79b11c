#!/usr/bin/env bash
# The libraries a browser build links (st_core, st_template_io, st_molecule,
# st_frame, st_app, st_plot) may call no POSIX file function and nothing of htslib: their
# undefined symbols (nm -u) must not name open/stat/mmap/popen/getenv/...,
# hts_*/fai_*, or anything that only st_io_files defines.
#   check_symbols.sh NM LIB...
set -u
nm=${1:?nm}
shift
forbidden='^(open|open64|openat|openat64|creat|stat|stat64|fstat|fstat64|lstat|lstat64|__xstat|__fxstat|__xstat64|__fxstat64|statx|mmap|mmap64|munmap|madvise|popen|pclose|fsync|fdatasync|pread|pread64|pwrite|pwrite64|read|write|close|unlink|rename|mkdir|opendir|readdir|getenv|secure_getenv|fopen|fopen64|freopen|tmpfile|dlopen|(hts|fai|bgzf|sam|bam|bcf|vcf)_.*)(@.*)?$'
status=0
for lib in "$@"; do
  bad=$("$nm" -u "$lib" | awk '$1=="U"{print $2}' | sort -u | grep -E "$forbidden" || true)
  # C++ symbols of the file layer (st_io_files): files.hpp, atomic_file, cache, Fasta, png.
  cxx=$("$nm" -u -C "$lib" | awk '$1=="U"{ $1=""; print }' | grep -E 'st::io::(read_file|MappedFile|AtomicFile|cache_|cached_genome|Fasta|write_png|read_png|load_genome\(|save_genome\(|read_template\(std::__cxx11::basic_string)' | sort -u || true)
  if [ -n "$bad$cxx" ]; then
    echo "$(basename "$lib") needs what a browser build does not have:"
    printf '%s\n' $bad
    [ -n "$cxx" ] && printf '%s\n' "$cxx"
    status=1
  else
    echo "$(basename "$lib"): no POSIX file calls, no htslib, no st_io_files"
  fi
done
exit $status
