// SPDX-License-Identifier: GPL-2.0-only
#include "reference_file.h"

#include <yaml.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace membrane_test {

namespace {

  std::string scalar_of(const yaml_event_t &event)
  {
    return std::string(reinterpret_cast<const char *>(event.data.scalar.value),
                       event.data.scalar.length);
  }

  // A one-line value that YAML reads back unchanged as a plain scalar.
  bool is_plain(const std::string &value)
  {
    if (value.empty() || value.find('\n') != std::string::npos) return false;
    if (value.front() == ' ' || value.back() == ' ' || value.back() == ':') return false;
    if (std::string("?:,[]{}#&*!|>'\"%@`").find(value.front()) != std::string::npos) return false;
    if (value.front() == '-' && (value.size() == 1 || value[1] == ' ')) return false;
    return value.find(": ") == std::string::npos && value.find(" #") == std::string::npos;
  }

}    // namespace

ReferenceFile ReferenceFile::read(const std::string &path)
{
  std::unique_ptr<FILE, int (*)(FILE *)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw std::runtime_error("cannot open reference file " + path);
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_file(&parser, file.get());
  ReferenceFile ref;
  std::string key;
  bool have_key = false, done = false;
  int depth = 0;
  while (!done) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      const std::string problem = parser.problem ? parser.problem : "unknown problem";
      const size_t line = parser.problem_mark.line + 1;
      yaml_parser_delete(&parser);
      throw std::runtime_error(path + ":" + std::to_string(line) + ": " + problem);
    }
    switch (event.type) {
      case YAML_MAPPING_START_EVENT:
      case YAML_SEQUENCE_START_EVENT:
        ++depth;
        break;
      case YAML_MAPPING_END_EVENT:
      case YAML_SEQUENCE_END_EVENT:
        --depth;
        break;
      case YAML_SCALAR_EVENT:
        if (depth != 1) {
          yaml_event_delete(&event);
          yaml_parser_delete(&parser);
          throw std::runtime_error(path + ": only a flat mapping of keys to strings is read");
        }
        if (have_key)
          ref.entries.emplace_back(key, scalar_of(event));
        else
          key = scalar_of(event);
        have_key = !have_key;
        break;
      case YAML_STREAM_END_EVENT:
        done = true;
        break;
      default:
        break;
    }
    yaml_event_delete(&event);
  }
  yaml_parser_delete(&parser);
  return ref;
}

void ReferenceFile::write(const std::string &path) const
{
  std::ostringstream out;
  out << "---\n";
  for (const auto &[key, value] : entries) {
    // one line (a literal block's keeps its newline): plain when YAML reads it back the same
    const bool one_line = value.find('\n') == value.size() - 1;
    const std::string single = one_line ? value.substr(0, value.size() - 1) : value;
    if (is_plain(single)) {
      out << key << ": " << single << "\n";
      continue;
    }
    out << key << ": |\n";
    std::istringstream in(value);
    std::string line;
    while (std::getline(in, line)) out << (line.empty() ? "" : "  ") << line << "\n";
  }
  out << "...\n";
  std::ofstream file(path);
  file << out.str();
  if (!file) throw std::runtime_error("cannot write reference file " + path);
}

bool ReferenceFile::has(const std::string &key) const
{
  for (const auto &entry : entries)
    if (entry.first == key) return true;
  return false;
}

std::string ReferenceFile::get(const std::string &key) const
{
  for (const auto &entry : entries)
    if (entry.first == key) return entry.second;
  throw std::runtime_error("reference file has no key '" + key + "'");
}

std::string ReferenceFile::get(const std::string &key, const std::string &fallback) const
{
  return has(key) ? get(key) : fallback;
}

double ReferenceFile::number(const std::string &key) const
{
  return std::stod(get(key));
}

std::vector<std::string> ReferenceFile::words(const std::string &key) const
{
  std::istringstream in(get(key, ""));
  std::vector<std::string> result;
  std::string word;
  while (in >> word) result.push_back(word);
  return result;
}

std::vector<std::string> ReferenceFile::lines(const std::string &key) const
{
  std::istringstream in(get(key, ""));
  std::vector<std::string> result;
  std::string line;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t") != std::string::npos) result.push_back(line);
  return result;
}

void ReferenceFile::set(const std::string &key, const std::string &value)
{
  for (auto &entry : entries)
    if (entry.first == key) {
      entry.second = value;
      return;
    }
  entries.emplace_back(key, value);
}

}    // namespace membrane_test
