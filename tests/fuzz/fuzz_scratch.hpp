#pragma once
// A scratch folder of this fuzzing process, for the loaders that read files.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace pe::fuzz {

inline const std::string& ScratchDir() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("pe_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

inline std::string WriteScratch(const std::string& name, const char* data, std::size_t size) {
  const std::string path = ScratchDir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(data, static_cast<long>(size));
  return path;
}

// ScratchDir()/name becomes a symbolic link to `target`; false when it cannot be made.
inline bool LinkScratch(const std::string& name, const std::string& target) {
  std::error_code ec;
  const std::filesystem::path link = std::filesystem::path(ScratchDir()) / name;
  std::filesystem::remove(link, ec);
  std::filesystem::create_directory_symlink(target, link, ec);
  return !ec;
}

}  // namespace pe::fuzz
