// The marker file every output folder amrtwin writes carries (`.amrtwin-result`): who wrote the
// folder, with which command, and every file and folder in it (a single output file has one
// beside it, `.NAME.amrtwin-result`, listing that file). A folder is amrtwin's to replace
// only when its marker is valid and it holds nothing the marker does not list. Staging folders
// carry a marker from their first moment, so a killed run's leftovers are recognisable as such.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace amr {

constexpr const char* kMarkerFile = ".amrtwin-result";

struct ResultMarker {
  enum class Kind { Result, Staging };
  Kind kind = Kind::Result;
  std::string command;               // the command line that wrote it
  std::vector<std::string> entries;  // relative paths, sorted; folders end in '/'; marker excluded
  // Each file's content hash (contentHash) as amrtwin wrote it: a file the user has edited since
  // keeps its name but is no longer amrtwin's to replace. Empty in a marker of an older amrtwin.
  std::map<std::string, std::string> hashes;
};

// FNV-1a, 64 bits, of the file's bytes, in hex: tells an edit apart, not an adversary.
std::string contentHash(const std::filesystem::path& file);
// The hashes of the regular files among `entries` below `folder`.
std::map<std::string, std::string> contentHashes(const std::filesystem::path& folder,
                                                 const std::vector<std::string>& entries);

std::string markerText(const ResultMarker& m);
// The folder's marker, or nothing when it has none, it is not a regular file, or not amrtwin's.
std::optional<ResultMarker> readMarker(const std::filesystem::path& folder);
// A single output file's marker (inverse --out, init --out): `.NAME.amrtwin-result` beside it,
// listing the file alone with its hash; read as a folder's is.
std::filesystem::path fileMarkerPath(const std::filesystem::path& file);
std::optional<ResultMarker> readMarkerFile(const std::filesystem::path& marker);
// Every entry below `folder` as a marker lists it (symbolic links and special files are listed
// with a trailing '@', so they never match a marker: amrtwin writes neither).
std::vector<std::string> listEntries(const std::filesystem::path& folder);
// Entries below `folder` that `marker` does not list (what amrtwin did not write), and the files
// it lists whose content differs from its hash, each with a trailing '!' (edited since).
std::vector<std::string> foreignEntries(const std::filesystem::path& folder,
                                        const ResultMarker& marker);

}  // namespace amr
