#pragma once
// Writing a file so that readers see either the old file or the complete new one: write to a
// temporary name beside it, then rename. An AtomicFile destroyed without commit() removes the
// temporary file.

#include <functional>
#include <ostream>
#include <string>

namespace taskanim::render {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& tempPath() const { return temp_; }
  /// Renames the temporary file to the final path; throws planner::Error if that fails.
  void commit();

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

/// Writes a file through a temporary beside it, renamed when complete: readers never see half a
/// file, and a failure leaves no file behind. `what` names it in errors ("trajectory").
void writeAtomically(const std::string& path, const char* what, const std::function<void(std::ostream&)>& write);

}  // namespace taskanim::render
