// SPDX-License-Identifier: GPL-2.0-only
// A reference file of tests/reference: a YAML mapping of keys to strings (plain scalars and
// literal blocks), read with libyaml and written back in the same key order. The keys and
// what the driver does with them: tests/reference/README.md.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace membrane_test {

class ReferenceFile {
 public:
  // Read `path`; throws std::runtime_error when it cannot be read or is not a flat mapping.
  static ReferenceFile read(const std::string &path);
  // Write every key in order: numbers and one-word values plain, the rest as literal blocks.
  void write(const std::string &path) const;

  bool has(const std::string &key) const;
  // The value of `key`; "" when `fallback` is given and the key is missing, else throws.
  std::string get(const std::string &key) const;
  std::string get(const std::string &key, const std::string &fallback) const;
  double number(const std::string &key) const;
  // Whitespace-separated words of `key` ("" -> none).
  std::vector<std::string> words(const std::string &key) const;
  // Non-empty lines of `key`.
  std::vector<std::string> lines(const std::string &key) const;
  // Set `key` (added at the end when new).
  void set(const std::string &key, const std::string &value);

 private:
  std::vector<std::pair<std::string, std::string>> entries;
};

}    // namespace membrane_test
