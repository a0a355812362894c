#pragma once
// Error types shared by all stages. The CLI maps them to exit codes:
// InputError -> 2 (bad file, key or value; nothing was written), RunError -> 3 (a run failed).
#include <stdexcept>
#include <string>

namespace oxfric {

class InputError : public std::runtime_error {
 public:
  // Message reads "FILE: key 'KEY': WHAT" (file or key may be empty).
  InputError(const std::string& file, const std::string& key, const std::string& what);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace oxfric
