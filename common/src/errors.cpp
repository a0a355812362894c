#include "oxfric/common/errors.hpp"

namespace oxfric {

static std::string format_input_error(const std::string& file, const std::string& key,
                                      const std::string& what) {
  std::string s;
  if (!file.empty()) s += file + ": ";
  if (!key.empty()) s += "key '" + key + "': ";
  return s + what;
}

InputError::InputError(const std::string& file, const std::string& key, const std::string& what)
    : std::runtime_error(format_input_error(file, key, what)), file_(file), key_(key) {}

}  // namespace oxfric
