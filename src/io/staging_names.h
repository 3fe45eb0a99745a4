// The hidden siblings a writer keeps beside its destination while it works:
// `.NAME.amrtwin-TAG-PID` (TAG: staging, old, partial). The PID says whose they are, so the next
// writer into the same destination removes those of processes that no longer run, and only those.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace amr {

std::filesystem::path siblingPath(const std::filesystem::path& dest, const std::string& tag);  // this process's
// Siblings of `dest` with this tag whose process has ended (a killed run's leftovers).
std::vector<std::filesystem::path> staleSiblings(const std::filesystem::path& dest, const std::string& tag);

}  // namespace amr
