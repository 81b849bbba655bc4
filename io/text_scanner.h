#pragma once
/// A tokenizer over an in-memory text buffer for the line-oriented readers
/// (MPC 1, Triangle .poly): white space separates tokens, `#` starts a comment.
#include <cstddef>
#include <string>
#include <string_view>

#include "io/progress_ticker.h"

namespace sdmesh::detail {

/// Splits a text into tokens, tracking the 1-based line of each, and parses
/// numbers with std::from_chars. Every failure throws InputError(file, line, ...).
/// The text must outlive the scanner. Not thread safe (one reader owns it).
class TextScanner {
 public:
  /// Scans text; file names the input in error messages.
  TextScanner(std::string_view text, std::string file);

  /// True when only white space and comments remain.
  bool at_end();
  /// The next token without consuming it (empty at the end of the text).
  std::string_view peek();
  /// The line of the next token, or the last line of the text at its end.
  long peek_line();
  /// Consumes the next token; what ("a point index") names it in the end-of-file message.
  std::string_view next(const char* what);
  /// The line of the token consumed last (1 before any).
  long line() const { return token_line_; }

  /// Why a token is not a number of the kind asked for (kNone: it is one).
  enum class NumberError { kNone, kInvalid, kOutOfRange, kNotFinite };
  /// Parses the whole token as read_double / read_integer do (one leading '+'
  /// allowed), for readers that split lines themselves.
  static NumberError parse_double(std::string_view token, double& value);
  static NumberError parse_integer(std::string_view token, long long& value);

  /// Parses the next token as a finite double (rejects "1.5x", "nan", "inf", 1e999).
  double read_double(const char* what);
  /// Parses the next token as a decimal integer with an optional sign (rejects "1.5", overflow).
  long long read_integer(const char* what);
  /// Consumes the next token and requires it to equal keyword.
  void expect_keyword(std::string_view keyword);

  /// An upper bound on the tokens left (each needs a character and a separator);
  /// lets readers reject absurd counts before allocating.
  std::size_t max_remaining_tokens() const;

  /// Names the section being read, for "unexpected end of file" messages.
  void set_section(const char* name, std::size_t n_declared);
  /// Records how many records of the current section are complete (and tells the
  /// progress ticker where the scanner stands).
  void set_records_read(std::size_t n) {
    n_read_ = n;
    tick();
  }
  /// Reports the position to the progress ticker, if any (ReadOptions::progress).
  void tick() {
    if (ticker_) ticker_->at(pos_);
  }
  /// The ticker that tick() reports to (may be null; must outlive the scanner's use).
  void set_progress(ProgressTicker* ticker) { ticker_ = ticker; }
  /// Leaves the current section (end-of-file messages name the token instead).
  void clear_section() { section_ = nullptr; }

  /// Where the scanner stands: the next unread character and its line. For a
  /// reader that parses a run of plain lines itself, then continues with seek().
  std::size_t position() const { return pos_; }
  long position_line() const { return line_; }
  /// Continues at character pos, on line `line`, as if it had been scanned to there.
  void seek(std::size_t pos, long line) {
    pos_ = pos;
    line_ = line;
    skipped_ = false;
  }

  /// The file name given at construction.
  const std::string& file() const { return file_; }
  /// Throws InputError(file, line, problem).
  [[noreturn]] void fail(long line, const std::string& problem) const;
  /// Throws InputError at the line of the token consumed last.
  [[noreturn]] void fail(const std::string& problem) const { fail(token_line_, problem); }

  /// A token quoted for a message: 'abc', shortened and with control characters escaped.
  static std::string quote(std::string_view token);

 private:
  void skip_space();
  [[noreturn]] void fail_end(const char* what);

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;       // next unread character
  long line_ = 1;             // line of text_[pos_]
  long token_line_ = 1;       // line of the token consumed last
  bool skipped_ = false;      // pos_ is at a token start or at the end
  const char* section_ = nullptr;
  std::size_t n_declared_ = 0;
  std::size_t n_read_ = 0;
  ProgressTicker* ticker_ = nullptr;
};

}  // namespace sdmesh::detail
