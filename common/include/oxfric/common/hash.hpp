#pragma once
#include <string>

namespace oxfric {
// FNV-1a 64-bit content hash, as "fnv1a64:<16 hex digits>". Identifies inputs; not cryptographic.
std::string content_hash(const std::string& bytes);
// Hash of a file's bytes; InputError if unreadable.
std::string file_hash(const std::string& path);
}  // namespace oxfric
