// Files that appear complete or not at all, and advisory locks on output folders.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ntrailer {

/// Writes `text` to `file` atomically: FILE.partial-PID, then a rename. On failure (e.g. a full
/// disk) the temporary file is removed and std::runtime_error("cannot write FILE: REASON") thrown.
void write_atomically(const std::filesystem::path& file, const std::string& text);

/// The same for the text that `pieces` make one after the other, written with writev(2) straight
/// from where they are (a sweep's runs.csv: its lines are kept row by row; joining them first
/// would write every byte once more, into fresh pages).
void write_atomically(const std::filesystem::path& file, const std::vector<std::string_view>& pieces);

/// An advisory lock (flock) on an output folder, held for the object's lifetime: FOLDER/.lock.
/// A second ntrailer process writing into the same folder gets InputError (exit 2) naming the
/// holder's pid instead of mixing its files with the first one's.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& folder);  // creates the folder
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace ntrailer
