// A new, empty folder under the system's temporary one (TMPDIR on POSIX), for the C++ tests that
// write files; "" if none could be made. std::filesystem rather than mkdtemp, which mingw-w64 has
// not. Include it before cmocka.h, whose fail() macro breaks <filesystem>.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>

inline std::string make_temporary_folder(const char *prefix) {
  std::error_code error;
  const std::filesystem::path base = std::filesystem::temp_directory_path(error);
  if (error) return "";
  const auto now = (unsigned long long)std::chrono::steady_clock::now().time_since_epoch().count();
  for (unsigned attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path folder = base / (prefix + std::to_string(now + attempt));
    if (std::filesystem::create_directory(folder, error)) return folder.generic_string();
  }
  return "";
}
