#pragma once
// The limits every JSON reader of the project checks on the raw text, before any parser runs.
//
// A JSON parser or the copies and printing of the tree it builds recurse once per nesting level:
// about 70 000 nested brackets (140 KB) overflow a thread's stack and take down the process that
// loaded the library. The scan below is a loop over the bytes, with no recursion and no
// allocation, so a hostile document is refused before anything can recurse on it. No file of the
// project nests deeper than 6 levels; law tables of the resolution study are well under 1 MB.
// Header-only, so that the runtime, the tools and the demo share the one rule.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

namespace friction_law::runtime {

inline constexpr std::size_t json_max_depth = 64;                    // nested objects and arrays
inline constexpr std::size_t json_max_bytes = std::size_t{64} << 20; // 64 MiB

// Empty when `text` is within the limits, else the reason ("nests deeper than 64 levels (at byte
// 70)"). Brackets inside strings do not count; the text need not be valid JSON (the parser that
// runs afterwards reports syntax errors).
inline std::string json_limits_violation(std::string_view text) {
  if (text.size() > json_max_bytes)
    return "is " + std::to_string(text.size()) + " bytes long; the limit is " + std::to_string(json_max_bytes) +
           " bytes";
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > json_max_depth)
        return "nests deeper than " + std::to_string(json_max_depth) + " levels of objects and arrays (at byte " +
               std::to_string(i) + ")";
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return {};
}

// Reads the whole stream into `text`, stopping once it holds more than json_max_bytes, so that a
// huge file is refused by json_limits_violation without being held in memory first. False on a
// read error (a directory, an I/O error), with `text` then incomplete.
inline bool read_json_text(std::istream& in, std::string& text) {
  text.clear();
  char buffer[65536];
  while (text.size() <= json_max_bytes) {
    in.read(buffer, sizeof buffer);
    if (in.gcount() <= 0) break;
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  return !in.bad();
}

} // namespace friction_law::runtime
