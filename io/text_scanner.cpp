#include "io/text_scanner.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include <sdmesh/error.h>

namespace sdmesh::detail {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool ends_token(char c) { return c == '\n' || c == '#' || is_blank(c); }

// "a point index" -> "point index", for messages that start with the noun.
std::string noun_of(const char* what) {
  std::string_view w(what);
  if (w.substr(0, 2) == "a ") w.remove_prefix(2);
  else if (w.substr(0, 3) == "an ") w.remove_prefix(3);
  return std::string(w);
}

// from_chars takes no leading '+'; accept exactly one in front of a digit or '.'.
const char* skip_plus(const char* b, const char* e) {
  if (e - b >= 2 && b[0] == '+' && (b[1] == '.' || (b[1] >= '0' && b[1] <= '9'))) return b + 1;
  return b;
}

}  // namespace

TextScanner::TextScanner(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {}

void TextScanner::skip_space() {
  if (skipped_) return;
  const std::size_t n = text_.size();
  const char* data = text_.data();
  while (pos_ < n) {
    const char c = data[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_blank(c)) {
      ++pos_;
    } else if (c == '#') {
      // The comment runs to the end of the line; the newline is counted above.
      const void* nl = std::memchr(data + pos_, '\n', n - pos_);
      pos_ = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - data) : n;
    } else {
      break;
    }
  }
  skipped_ = true;
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

std::string_view TextScanner::peek() {
  skip_space();
  std::size_t end = pos_;
  while (end < text_.size() && !ends_token(text_[end])) ++end;
  return text_.substr(pos_, end - pos_);
}

long TextScanner::peek_line() {
  skip_space();
  if (pos_ < text_.size()) return line_;
  // At the end: the last line, not the empty one after a final newline.
  if (!text_.empty() && text_.back() == '\n' && line_ > 1) return line_ - 1;
  return line_;
}

std::string_view TextScanner::next(const char* what) {
  skip_space();
  if (pos_ >= text_.size()) fail_end(what);
  const std::size_t start = pos_;
  const char* data = text_.data();
  const std::size_t n = text_.size();
  while (pos_ < n && !ends_token(data[pos_])) ++pos_;
  token_line_ = line_;
  skipped_ = false;
  return text_.substr(start, pos_ - start);
}

TextScanner::NumberError TextScanner::parse_double(std::string_view token, double& value) {
  const char* e = token.data() + token.size();
  const char* b = skip_plus(token.data(), e);
  value = 0;
  const auto r = std::from_chars(b, e, value, std::chars_format::general);
  if (r.ptr != e || r.ec == std::errc::invalid_argument) return NumberError::kInvalid;
  if (r.ec == std::errc::result_out_of_range) return NumberError::kOutOfRange;
  if (!std::isfinite(value)) return NumberError::kNotFinite;
  return NumberError::kNone;
}

TextScanner::NumberError TextScanner::parse_integer(std::string_view token, long long& value) {
  const char* e = token.data() + token.size();
  const char* b = skip_plus(token.data(), e);
  value = 0;
  const auto r = std::from_chars(b, e, value, 10);
  if (r.ptr != e || r.ec == std::errc::invalid_argument) return NumberError::kInvalid;
  if (r.ec == std::errc::result_out_of_range) return NumberError::kOutOfRange;
  return NumberError::kNone;
}

double TextScanner::read_double(const char* what) {
  const std::string_view token = next(what);
  double value = 0;
  switch (parse_double(token, value)) {
    case NumberError::kNone: break;
    case NumberError::kInvalid: fail("expected " + std::string(what) + ", found " + quote(token));
    case NumberError::kOutOfRange: fail(noun_of(what) + " is out of range: " + quote(token));
    case NumberError::kNotFinite: fail(noun_of(what) + " is not finite: " + quote(token));
  }
  return value;
}

long long TextScanner::read_integer(const char* what) {
  const std::string_view token = next(what);
  long long value = 0;
  switch (parse_integer(token, value)) {
    case NumberError::kNone: break;
    case NumberError::kInvalid: fail("expected " + std::string(what) + ", found " + quote(token));
    case NumberError::kOutOfRange:
    case NumberError::kNotFinite: fail(noun_of(what) + " is out of range: " + quote(token));
  }
  return value;
}

void TextScanner::expect_keyword(std::string_view keyword) {
  const std::string expected = "'" + std::string(keyword) + "'";
  const std::string_view token = next(expected.c_str());
  if (token != keyword) fail("expected " + expected + ", found " + quote(token));
}

std::size_t TextScanner::max_remaining_tokens() const {
  return (text_.size() - pos_ + 1) / 2;
}

void TextScanner::set_section(const char* name, std::size_t n_declared) {
  section_ = name;
  n_declared_ = n_declared;
  n_read_ = 0;
}

void TextScanner::fail(long line, const std::string& problem) const {
  throw InputError(file_, line, problem);
}

void TextScanner::fail_end(const char* what) {
  const long line = peek_line();
  if (section_) {
    fail(line, "unexpected end of file in section '" + std::string(section_) + "' (read " +
                   std::to_string(n_read_) + " of " + std::to_string(n_declared_) +
                   " records)");
  }
  fail(line, "unexpected end of file, expected " + std::string(what));
}

std::string TextScanner::quote(std::string_view token) {
  // At most kMaxShown characters of the message, however many escapes they take.
  constexpr std::size_t kMaxShown = 40;
  static const char kHex[] = "0123456789abcdef";
  std::string s = "'";
  std::size_t shown = 0;
  for (const char c : token) {
    const auto u = static_cast<unsigned char>(c);
    const bool escape = u < 0x20 || u >= 0x7f;
    const std::size_t width = escape ? 4 : 1;
    if (shown + width > kMaxShown) {
      s += "...";
      break;
    }
    if (escape) {
      s += "\\x";
      s += kHex[u >> 4];
      s += kHex[u & 15];
    } else {
      s += c;
    }
    shown += width;
  }
  return s + "'";
}

}  // namespace sdmesh::detail
