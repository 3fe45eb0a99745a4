// A run folder that appears whole or not at all: files are written into a sibling staging folder
// that is renamed into place by commit(); if anything fails first, the staging folder is removed
// and no earlier result at the destination is touched.
#pragma once

#include <string>

namespace amr {

class OutputDir {
 public:
  explicit OutputDir(std::string destination);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Where to write `file` (or a folder) now; creates its parent folders.
  std::string path(const std::string& file) const;
  void commit();  // replaces the destination with what was written

 private:
  std::string destination_, staging_;
  bool committed_ = false;
};

// Writes a whole text file or throws std::runtime_error naming it.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace amr
