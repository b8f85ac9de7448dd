#include <gtest/gtest.h>

#include "skillforge/settings.hpp"

using skillforge::InputError;
using skillforge::Value;

namespace {
Value sample() {
  Value g = Value::group();
  g.path = "algorithm";
  g.where = {"run.cfg", 3};
  Value pop(40);
  pop.path = "algorithm.popSize";
  pop.where = {"run.cfg", 4};
  g.set("popSize", pop);
  g.set("rate", Value(0.5));
  g.set("names", Value(Value::Items{Value("a"), Value("b")}));
  return g;
}
}  // namespace

TEST(Settings, TypedAccess) {
  const Value g = sample();
  EXPECT_EQ(g.integer("popSize"), 40);
  EXPECT_DOUBLE_EQ(g.real("popSize"), 40.0);  // an integer reads as a number
  EXPECT_DOUBLE_EQ(g.real("rate"), 0.5);
  EXPECT_EQ(g.texts("names"), (std::vector<std::string>{"a", "b"}));
}

TEST(Settings, WrongTypeNamesFileLineAndPath) {
  const Value g = sample();
  try {
    (void)g.text("popSize");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "run.cfg:4: 'algorithm.popSize' must be a string, not an integer");
  }
}

TEST(Settings, MissingKeyNamesTheGroup) {
  const Value g = sample();
  try {
    (void)g.integer("nElite");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "run.cfg:3: 'algorithm' has no setting 'nElite'");
  }
}
