#pragma once
// How `tamp` prints a failure: one line on stderr. A message may quote what it was given (a
// token of an input file, an option's value), and that can be megabytes long or hold line
// breaks; the line stays readable whatever it quotes.
#include <string>

namespace tamp::apps {

/// The longest token (a run without blanks) printed whole, room for any sensible path; longer
/// ones keep their start, then "...", then how long they were.
inline constexpr std::size_t kMaxTokenChars = 300;

/// `message` with every token longer than kMaxTokenChars cut and every line break or other
/// control character shown as a blank, so it is one line of reasonable length.
std::string cutLongTokens(const std::string& message);

/// Writes cutLongTokens(message) and a line end on stderr.
void printError(const std::string& message);

}  // namespace tamp::apps
