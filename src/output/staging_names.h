// The hidden siblings a writer keeps beside its destination while it works:
// `.NAME.amrtwin-TAG-PID` (TAG: staging, old, partial). The PID says whose they are, so the next
// writer into the same destination removes those of processes that no longer run, and only those.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace amr {

std::filesystem::path siblingPath(const std::filesystem::path& dest,
                                  const std::string& tag);  // this process's
// Siblings of `dest` with this tag whose process has ended (a killed run's leftovers). Call it
// before making this process's own.
std::vector<std::filesystem::path> staleSiblings(const std::filesystem::path& dest,
                                                 const std::string& tag);

// Creates `folder` and its missing parents; returns those it created, outermost first.
std::vector<std::filesystem::path> createFolders(const std::filesystem::path& folder);
// Removes the folders createFolders made that are still empty (a failed writer leaves none behind).
void removeEmptyFolders(const std::vector<std::filesystem::path>& created);

}  // namespace amr
