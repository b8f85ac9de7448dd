#include "sexp.hpp"

#include <algorithm>
#include <charconv>
#include <iterator>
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
  // A list's items are gathered on one stack shared by all levels, then moved into a vector of
  // exactly their number: one allocation per list, none to grow it.
  SExp list() {
    const std::size_t start = at_, first = stack_.size();
    ++at_;  // '('
    SExp e;
    e.is_list = true;
    while (true) {
      skipSpace();
      if (at_ >= text_.size()) fail("'(' at byte " + std::to_string(start) + " is never closed");
      const char c = text_[at_];
      if (c == ')') {
        ++at_;
        e.items.reserve(stack_.size() - first);
        std::move(stack_.begin() + static_cast<std::ptrdiff_t>(first), stack_.end(), std::back_inserter(e.items));
        stack_.resize(first);
        return e;
      }
      if (c == '(') {
        SExp child = list();
        stack_.push_back(std::move(child));
        continue;
      }
      const std::size_t begin = at_;
      while (at_ < text_.size() && !isSpace(text_[at_]) && text_[at_] != '(' && text_[at_] != ')') ++at_;
      SExp atom;
      atom.atom = text_.substr(begin, at_ - begin);
      stack_.push_back(std::move(atom));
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
  std::vector<SExp> stack_;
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
  const std::string_view text = items[i].atom;
  double v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw ProtocolError("(" + std::string(head()) + " ...): " + std::string(what) + " '" + std::string(text) +
                        "' is not a number");
  return v;
}

std::vector<SExp> parseMessage(std::string_view text) { return Parser(text).all(); }

}  // namespace skillforge::simspark
