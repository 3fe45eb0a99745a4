// Where a command may write, and what it must never replace. Every writer (run, sweep,
// merge-sweeps, inverse) checks its destination twice: before any work, so a refusal costs the user
// nothing, and again just before it replaces anything. A refusal is an InputError naming the path
// (exit 2), and nothing has been touched.
//
// A folder destination may be replaced only when it is missing, empty, or an earlier amrtwin
// result that holds nothing its marker does not list. Never: `/`, the home folder, the current
// folder or one that contains it, a folder that contains one of the command's inputs, a symbolic
// link, a mount point, or an existing file.
// A file destination (inverse --out, init --out) may be replaced only when amrtwin wrote it and
// it is unchanged since (the content hash in its marker beside it, output/output_file.h), or the
// user said --overwrite; never when it is an input. A file that begins with amrtwin's first line
// but has no marker is refused with a message saying so.
#pragma once

#include <string>
#include <vector>

namespace amr {

struct OutputTarget {
  std::string path;                 // as the user gave it
  std::vector<std::string> inputs;  // the files the command reads ("<embedded>/..." are skipped)
  std::string command;              // the command line, recorded in the result's marker
};

void checkFolderTarget(const OutputTarget& target);

struct FileTargetRules {
  std::string own_first_line;  // the first line of the files amrtwin writes there
  bool overwrite = false;      // the user allowed replacing a file amrtwin did not write
};
void checkFileTarget(const OutputTarget& target, const FileTargetRules& rules);

// The command line as one string, arguments with spaces or quotes in single quotes.
std::string commandLine(int argc, const char* const* argv);

}  // namespace amr
