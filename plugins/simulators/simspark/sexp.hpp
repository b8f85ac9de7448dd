// SimSpark's messages are S-expressions: "(time (now 12.34))(HJ (n hj1) (ax -0.00))...".
// A message is a sequence of them; an expression is an atom or a parenthesized list.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <skillforge/error.hpp>

namespace skillforge::simspark {

// A message that is not what the protocol says: the text names where (byte offset) and what.
struct ProtocolError : RuntimeError {
  using RuntimeError::RuntimeError;
};

// Atoms are views into the parsed message's text, which must outlive the expressions (a full
// state is 10 KB of them, every cycle: copying each atom was a third of the backend's time).
struct SExp {
  std::string_view atom;      // set for an atom
  std::vector<SExp> items;    // set for a list
  bool is_list = false;

  // A list's first item, when it is an atom: the expression's name ("time", "HJ", "n").
  std::string_view head() const;
  // The list item named `name` (a list whose head is `name`), or null.
  const SExp* find(std::string_view name) const;
  // The atom at position i of a list, as a number. Throws ProtocolError naming `what`.
  double number(std::size_t i, std::string_view what) const;
};

// Parses a whole message. Throws ProtocolError for unbalanced parentheses or stray text. The
// expressions refer to `text`: keep it while they are used.
std::vector<SExp> parseMessage(std::string_view text);

}  // namespace skillforge::simspark
