#pragma once
// Output files appear whole or not at all: data go to "NAME.tmp.PID" beside the
// target and are renamed over it on commit(). An uncommitted file is removed.
#include <filesystem>
#include <fstream>
#include <string>

namespace oxfric {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target, std::ios::openmode mode = std::ios::out);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::filesystem::path& temp_path() const { return temp_; }
  void commit();  // flush, close, rename; RunError on failure

 private:
  std::filesystem::path target_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes content to path atomically (creates parent folders).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// A temporary path beside target, for writers that create files themselves (HDF5, gnuplot).
std::filesystem::path temp_path_for(const std::filesystem::path& target);
// Renames temp over target; RunError on failure.
void commit_temp(const std::filesystem::path& temp, const std::filesystem::path& target);

}  // namespace oxfric
