#include "sexp.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace skillforge::simspark {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  std::vector<SExp> all() {
    std::vector<SExp> out;
    skipSpace();
    while (at_ < text_.size()) {
      if (text_[at_] != '(') fail("text outside parentheses");
      out.push_back(list());
      skipSpace();
    }
    return out;
  }

 private:
  SExp list() {
    const std::size_t start = at_;
    ++at_;  // '('
    SExp e;
    e.is_list = true;
    while (true) {
      skipSpace();
      if (at_ >= text_.size()) fail("'(' at byte " + std::to_string(start) + " is never closed");
      const char c = text_[at_];
      if (c == ')') {
        ++at_;
        return e;
      }
      if (c == '(') {
        e.items.push_back(list());
        continue;
      }
      const std::size_t begin = at_;
      while (at_ < text_.size() && !isSpace(text_[at_]) && text_[at_] != '(' && text_[at_] != ')') ++at_;
      SExp atom;
      atom.atom = std::string(text_.substr(begin, at_ - begin));
      e.items.push_back(std::move(atom));
    }
  }

  void skipSpace() {
    while (at_ < text_.size() && (isSpace(text_[at_]) || text_[at_] == '\0')) ++at_;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw ProtocolError("malformed S-expression at byte " + std::to_string(at_) + ": " + what);
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

}  // namespace

std::string_view SExp::head() const {
  if (!is_list || items.empty() || items[0].is_list) return {};
  return items[0].atom;
}

const SExp* SExp::find(std::string_view name) const {
  for (const SExp& item : items)
    if (item.head() == name) return &item;
  return nullptr;
}

double SExp::number(std::size_t i, std::string_view what) const {
  if (!is_list || i >= items.size() || items[i].is_list)
    throw ProtocolError("(" + std::string(head()) + " ...) lacks " + std::string(what));
  const std::string& text = items[i].atom;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw ProtocolError("(" + std::string(head()) + " ...): " + std::string(what) + " '" + text + "' is not a number");
  return v;
}

std::vector<SExp> parseMessage(std::string_view text) { return Parser(text).all(); }

}  // namespace skillforge::simspark
