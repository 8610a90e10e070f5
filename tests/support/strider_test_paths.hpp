#pragma once
// Where tests find reference data. The environment variables STRIDER_SHARED_DIR and
// STRIDER_SOURCE_DIR override the paths compiled in (useful when the build tree moves).

#include <cstdlib>
#include <filesystem>
#include <string>

namespace strider::testing {

inline std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("STRIDER_SHARED_DIR")) return env;
  return STRIDER_SHARED_DIR;
}

inline std::filesystem::path source_dir() {
  if (const char* env = std::getenv("STRIDER_SOURCE_DIR")) return env;
  return STRIDER_SOURCE_DIR;
}

inline std::filesystem::path simspark_dir() { return shared_dir() / "simspark"; }

}  // namespace strider::testing
