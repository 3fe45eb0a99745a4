// A run folder that appears whole or not at all, and that replaces only amrtwin's own results.
// Files are written into a staging folder beside the destination (`.NAME.amrtwin-staging-PID`,
// marked from its first moment). commit() checks the destination again, sets the earlier result
// aside, renames the new one in, and only then removes the earlier one; if any step fails, the
// earlier result is back in place, whole. An uncommitted OutputDir removes its staging folder; the
// next OutputDir into the same destination removes what a killed run left (marked, its process
// gone), and puts back an earlier result that a run killed between its two renames had set aside.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "output/output_target.h"

namespace amr {

class OutputDir {
 public:
  explicit OutputDir(OutputTarget target);  // checks the target (InputError) and stages
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Where to write `file` (or a folder) now; creates its parent folders.
  std::string path(const std::string& file) const;
  const std::filesystem::path& destination() const { return destination_; }  // absolute
  void commit();

 private:
  OutputTarget target_;
  std::filesystem::path destination_, staging_;
  std::vector<std::filesystem::path> created_;  // parent folders this writer made
  bool committed_ = false;
};

// Writes a whole text file or throws std::runtime_error naming it (a full disk included).
void writeTextFile(const std::string& path, const std::string& text);
// The same for a file streamed by `fill`, piece by piece, so that it is never held whole.
void writeStreamedFile(const std::string& path, const std::function<void(std::ostream&)>& fill);
// "cannot write 'PATH'", with errno's reason when it has one.
std::string cannotWrite(const std::string& path);

}  // namespace amr
