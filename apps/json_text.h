// JSON text for the files the program writes (run.json, study.json).
#pragma once
#include <string>

namespace slidebeam {

/// `s` as a JSON string literal: quotes and backslashes escaped, a newline as \n, other
/// control characters as blanks.
inline std::string jsonString(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      r += '\\', r += c;
    else if (c == '\n')
      r += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20)
      r += ' ';
    else
      r += c;
  }
  return r + "\"";
}

}  // namespace slidebeam
