#include "output/result_marker.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace amr {

namespace fs = std::filesystem;

namespace {
constexpr const char* kWriter = "amrtwin";
constexpr std::uintmax_t kMaxMarkerBytes = 16 << 20;  // a marker lists at most a few thousand names
}  // namespace

std::string markerText(const ResultMarker& m) {
  nlohmann::json j;
  j["written_by"] = kWriter;
  j["version"] = AMRTWIN_VERSION;
  j["kind"] = m.kind == ResultMarker::Kind::Result ? "result" : "staging";
  j["command"] = m.command;
  j["entries"] = m.entries;
  j["hashes"] = m.hashes;
  return j.dump(1) + "\n";
}

std::string contentHash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(chunk[i]);
      h *= 1099511628211ull;  // FNV prime
    }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::map<std::string, std::string> contentHashes(const fs::path& folder,
                                                 const std::vector<std::string>& entries) {
  std::map<std::string, std::string> h;
  for (const std::string& e : entries)
    if (!e.empty() && e.back() != '/' && e.back() != '@') h[e] = contentHash(folder / e);
  return h;
}

fs::path fileMarkerPath(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + kMarkerFile);
}

std::optional<ResultMarker> readMarker(const fs::path& folder) {
  return readMarkerFile(folder / kMarkerFile);
}

std::optional<ResultMarker> readMarkerFile(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(p, ec)) || fs::file_size(p, ec) > kMaxMarkerBytes ||
      ec)
    return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  auto isString = [&](const char* key) { return j.contains(key) && j[key].is_string(); };
  if (!j.is_object() || !isString("written_by") || j["written_by"] != kWriter ||
      !isString("kind") || !isString("command") || !j.contains("entries") ||
      !j["entries"].is_array())
    return std::nullopt;
  ResultMarker m;
  const std::string kind = j["kind"];
  if (kind != "result" && kind != "staging") return std::nullopt;
  m.kind = kind == "result" ? ResultMarker::Kind::Result : ResultMarker::Kind::Staging;
  m.command = j["command"];
  for (const auto& e : j["entries"]) {
    if (!e.is_string()) return std::nullopt;
    m.entries.push_back(e);
  }
  if (j.contains("hashes")) {
    if (!j["hashes"].is_object()) return std::nullopt;
    for (const auto& [name, hash] : j["hashes"].items()) {
      if (!hash.is_string()) return std::nullopt;
      m.hashes[name] = hash;
    }
  }
  return m;
}

std::vector<std::string> listEntries(const fs::path& folder) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = it->path().lexically_relative(folder).generic_string();
    if (rel == kMarkerFile) continue;
    const fs::file_status st = it->symlink_status();
    if (fs::is_directory(st))
      out.push_back(rel + "/");
    else if (fs::is_regular_file(st))
      out.push_back(rel);
    else
      out.push_back(rel + "@");
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> foreignEntries(const fs::path& folder, const ResultMarker& marker) {
  std::vector<std::string> listed = marker.entries, found = listEntries(folder), foreign;
  std::sort(listed.begin(), listed.end());
  std::set_difference(found.begin(), found.end(), listed.begin(), listed.end(),
                      std::back_inserter(foreign));
  for (const auto& [name, hash] : marker.hashes)
    if (std::binary_search(found.begin(), found.end(), name) && contentHash(folder / name) != hash)
      foreign.push_back(name + "!");
  return foreign;
}

}  // namespace amr
