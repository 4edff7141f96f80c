#pragma once
// The spelling of values in the report files the pipelines write (stages.csv / stages.json, summaries): one
// escaping per format, one format for milliseconds.
#include <cstdio>
#include <string>

namespace covis {

// `s` as the inside of a JSON string: quotes and backslashes escaped, control characters as \u00XX.
inline std::string JsonEscape(const std::string& s) {
  static const char kHex[] = "0123456789abcdef";
  std::string o;
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      o += "\\u00";
      o += kHex[(c >> 4) & 0xF];
      o += kHex[c & 0xF];
    } else {
      o += c;
    }
  }
  return o;
}

// `s` as one CSV field: quoted (quotes doubled) when it holds a comma, quote or line break, which become a space.
inline std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (const char c : s) {
    if (c == '"') o += '"';
    o += c == '\n' ? ' ' : c;
  }
  return o + "\"";
}

// Seconds as milliseconds with three decimals ("12.345").
inline std::string MsText(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", seconds * 1e3);
  return buf;
}

}  // namespace covis
