#pragma once
// Shared by the fuzz targets (docs/reliability.md): the oracle helpers and a per-process scratch folder. Each
// target defines LLVMFuzzerTestOneInput; with RCBF_FUZZ it is a libFuzzer program, else replay_main.cpp feeds it
// its committed corpus (the CTest tests fuzz_corpus_*).
//
// The oracle of every reader: a file either reads, and then what it read survives the reader's own writer
// (write, read again, the same), or it is refused with rcbf::InputError (one line, the CLI's exit 2). Any other
// exception (a plain std::invalid_argument, std::out_of_range, a YAML exception that escaped: the CLI's exit 3, "a
// bug in rcbf") escapes LLVMFuzzerTestOneInput and ends the program (std::terminate): a finding, like a sanitizer
// report, a hang or a leak.
#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace rcbf::fuzz {

// The data folder (config/, models/, gaits/) of the targets: the source tree they were built from.
inline const bool kDataRootSet = (rcbf::setDataRoot(RCBF_SOURCE_DIR), true);

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A finding that is no exception or sanitizer report (a broken round trip): the message, then abort().
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz oracle: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// This process's scratch folder (in /dev/shm when there is one: every input is written to a file).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path root =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    std::filesystem::path d = root / ("rcbf-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes `bytes` to scratch()/name and returns the path.
inline std::string writeFile(const std::string& name, const std::string& bytes) {
  const std::filesystem::path p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  return p.string();
}

// Runs read(); true if it returned, false if it refused the input with rcbf::InputError. Anything else escapes.
template <class Read>
bool accepts(Read&& read) {
  try {
    read();
    return true;
  } catch (const rcbf::InputError&) {
    return false;
  }
}

}  // namespace rcbf::fuzz
