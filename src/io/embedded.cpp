#include "io/embedded.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace amr {

namespace fs = std::filesystem;

TextFile readText(const std::string& path) {
  const std::string prefix = kEmbeddedPrefix;
  if (path.rfind(prefix, 0) == 0) {
    const std::string rel = path.substr(prefix.size());
    for (const auto& f : embedded::files())
      if (f.path == rel) return {path, f.text};
    throw InputError({path, 0, ""}, "one of the files built into amrtwin");
  }
  if (fs::is_directory(path)) throw InputError({path, 0, ""}, "a file, not a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "an existing, readable file");
  std::ostringstream s;
  s << in.rdbuf();
  return {path, s.str()};
}

std::string resolveRelative(const std::string& base, const std::string& rel) {
  if (fs::path(rel).is_absolute()) return rel;
  const std::string prefix = kEmbeddedPrefix;
  if (base.rfind(prefix, 0) == 0) {
    const fs::path p = (fs::path(base.substr(prefix.size())).parent_path() / rel).lexically_normal();
    return prefix + p.generic_string();
  }
  return (fs::path(base).parent_path() / rel).lexically_normal().string();
}

}  // namespace amr
