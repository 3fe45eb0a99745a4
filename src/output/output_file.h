// One output file that appears whole or not at all (inverse --out): streamed by write() into a
// hidden sibling (`.NAME.amrtwin-partial-PID`), so no more of it is held than one piece, and
// renamed over the destination by commit(), which then writes its marker beside it
// (`.NAME.amrtwin-result`, output/result_marker.h: the file's content hash), so that a file the
// user edited since is not replaced without --overwrite. The destination is
// checked (checkFileTarget) before the work and again before the rename; an uncommitted
// OutputFile removes its partial file, and the next one into the same destination removes the
// partial files of processes that no longer run.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "output/output_target.h"

namespace amr {

class OutputFile {
 public:
  OutputFile(OutputTarget target, FileTargetRules rules);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Appends to the partial file, which the first call creates (with the destination's folders).
  void write(const std::string& text);
  void commit();

 private:
  OutputTarget target_;
  FileTargetRules rules_;
  std::filesystem::path destination_, partial_;
  std::ofstream out_;
  std::vector<std::filesystem::path> created_;  // parent folders made at commit
  bool committed_ = false;
};

}  // namespace amr
