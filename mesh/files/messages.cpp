#include "files/messages.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace hs {

std::string one_line(const std::string& message) {
  constexpr std::size_t kQuoted = 200;
  std::string out;
  std::size_t quote_start = std::string::npos;  // where the open quote's text begins in `out`
  for (std::size_t i = 0; i < message.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(message[i]);
    if (c == '\'' ) {
      if (quote_start == std::string::npos) quote_start = out.size() + 1;
      else {
        const std::size_t length = out.size() - quote_start;
        if (length > kQuoted)
          out = out.substr(0, quote_start + kQuoted) + "...(" + std::to_string(length - kQuoted) + " more)";
        quote_start = std::string::npos;
      }
      out += '\'';
    } else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else out += static_cast<char>(c);
  }
  // An unclosed quote (or a long message without quotes): the whole line is bounded too.
  constexpr std::size_t kLine = 2000;
  if (out.size() > kLine) out = out.substr(0, kLine) + "...(" + std::to_string(out.size() - kLine) + " more)";
  return out;
}

bool names_stdout(int argc, char** argv) {
  struct stat out {};
  if (::fstat(1, &out) != 0) return false;
  for (int i = 2; i < argc; ++i) {
    struct stat st {};
    if (argv[i][0] != '-' && ::stat(argv[i], &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino) return true;
  }
  return false;
}

void progress_line(const std::string& command, const std::string& text) {
  // A line that begins with '\r' updates the one before: redrawn in place on a terminal, a
  // plain line elsewhere (a log keeps every tick).
  static const bool terminal = ::isatty(2) != 0;
  static bool open_line = false;  // a redrawn line is on the terminal, unfinished
  if (!text.empty() && text[0] == '\r') {
    if (terminal) {
      std::cerr << "\r\033[K[" << command << "] " << text.substr(1) << std::flush;
      open_line = true;
    } else {
      std::cerr << "[" << command << "] " << text.substr(1) << std::endl;
    }
    return;
  }
  if (open_line) std::cerr << "\n";
  open_line = false;
  std::cerr << "[" << command << "] " << text << std::endl;
}

}  // namespace hs
