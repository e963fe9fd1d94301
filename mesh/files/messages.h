// Messages for a person at a terminal: errors as one safe line, progress on stderr, and
// whether an argument names the file stdout is.
#pragma once

#include <string>

namespace hs {

// A message for one line of stderr: control characters escaped (\n, \x1b), every quoted
// input ('...') longer than 200 characters cut to its first 200 with the count of the rest,
// the whole line bounded at 2,000.
std::string one_line(const std::string& message);

// Whether an argument after the command names the file that stdout is (the same device and
// inode: /dev/stdout, /proc/self/fd/1, or the file it is redirected to).
bool names_stdout(int argc, char** argv);

// A line of progress on stderr: "[command] text". A text that begins with '\r' updates the
// line before: redrawn in place on a terminal, a plain line elsewhere (a log keeps every tick).
void progress_line(const std::string& command, const std::string& text);

}  // namespace hs
