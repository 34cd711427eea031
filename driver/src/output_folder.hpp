// SPDX-License-Identifier: MIT
#pragma once
// The output folder of a command (--out). It is checked before the
// computation, so that an unusable folder is refused before the work is
// done and lost, and its files are written all at once after it, so that an
// error (a full disk, a file-size limit) leaves the folder as it was: never a
// new file beside an old one of another run.

#include <string>
#include <vector>

namespace pdem::damper {

struct OutputFile {
  std::string name;  // a plain file name, within the folder
  std::string content;
};

// A command's --out folder; an empty name means none (write does nothing).
class OutputFolder {
 public:
  // Creates the folder (and its parents) and checks that files can be
  // created in it and that none of `names` is a folder there; throws
  // SceneError (bad input: the --out argument) naming the folder and the cause.
  // `option` names the argument in the messages.
  OutputFolder(std::string path, const std::vector<std::string>& names, std::string option = "--out");
  // A folder this created and nothing was written to is removed again.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes every file under a temporary name that is created exclusively, so
  // that no planted file or symbolic link is ever written through, and
  // renames them into place only once all are complete. On a failure to
  // write, the temporary files are removed, the existing files are left as
  // they were, and std::runtime_error names the file and the cause. (The
  // renames, within one folder, follow one another: were one of them to fail,
  // the files renamed before it would stay.)
  void write(const std::vector<OutputFile>& files);

  const std::string& path() const { return folder_; }
  bool empty() const { return folder_.empty(); }

 private:
  std::string folder_, option_;
  std::string absolute_;  // the folder's absolute path where this created it, for the signal handlers
  bool created_ = false, written_ = false;
};

// Has SIGINT, SIGTERM and SIGHUP remove the folders OutputFolders created
// and have not written to (where still empty), then end the process by the
// signal. For the pdem executable's main; a program that links the driver
// keeps its own handlers.
void remove_created_folders_on_signals();

}  // namespace pdem::damper
