#include "error_line.h"

#include <algorithm>
#include <iostream>
#include <string_view>

namespace tamp::apps {

std::string cutLongTokens(const std::string& message) {
  std::string out;
  out.reserve(std::min(message.size(), std::size_t{4096}));
  std::size_t token_start = 0;  // where the current token began in `message`
  for (std::size_t i = 0; i <= message.size(); ++i) {
    const bool end = i == message.size();
    const unsigned char c = end ? ' ' : static_cast<unsigned char>(message[i]);
    const bool blank = c == ' ' || c < 0x20 || c == 0x7f;
    if (!blank) continue;
    std::size_t length = i - token_start;
    if (length > kMaxTokenChars) {
      // Punctuation glued to the end ("NAME:") belongs to the message, not to the token.
      std::size_t glued = 0;
      while (glued < 2 &&
             std::string_view(":,;.)'\"").find(message[i - 1 - glued]) != std::string_view::npos)
        ++glued;
      length -= glued;
      out += message.substr(token_start, kMaxTokenChars / 4) + "... (" + std::to_string(length) +
             " characters)" + message.substr(i - glued, glued);
    } else
      out += message.substr(token_start, length);
    if (!end) out += ' ';
    token_start = i + 1;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

void printError(const std::string& message) {
  std::cerr << cutLongTokens(message) << std::endl;
}

}  // namespace tamp::apps
