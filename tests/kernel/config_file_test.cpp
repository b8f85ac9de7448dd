#include <gtest/gtest.h>

#include "core/config_file.hpp"
#include "run_command.hpp"

using namespace skillforge;
using namespace skillforge::kernel;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const SettingsSchema kSchema = {
    {"popSize", Value(20), "population size", 2, 1000},
    {"pMutate", Value(0.1), "mutation probability", 0, 1},
    {"elitist", Value(true), "keep the best"},
    listSetting("slots", Value::Type::String, {}, "slots to optimize"),
    requiredSetting("behavior", Value(""), "the behaviour file"),
};
}  // namespace

class ConfigFile : public ::testing::Test {
 protected:
  std::filesystem::path dir = test::testDir();
  std::string write(const std::string& text) { return test::writeConfig(dir, "c.cfg", text); }
};

TEST_F(ConfigFile, ReadsTypesAndLocations) {
  const Settings s = readConfigFile(write("a = 1;\nb = { c = 2.5; d = \"x\"; e = [1, 2]; };\n"));
  EXPECT_EQ(s.integer("a"), 1);
  const Value& b = s.at("b");
  EXPECT_DOUBLE_EQ(b.real("c"), 2.5);
  EXPECT_EQ(b.text("d"), "x");
  EXPECT_EQ(b.reals("e"), (std::vector<double>{1, 2}));
  EXPECT_EQ(b.at("d").where.line, 2);
  EXPECT_EQ(b.at("d").path, "b.d");
}

TEST_F(ConfigFile, SyntaxErrorGivesFileAndLine) {
  const std::string file = write("a = 1;\nb = { c = ; };\n");
  EXPECT_EQ(errorOf([&] { readConfigFile(file); }).rfind(file + ":2: syntax error", 0), 0u)
      << errorOf([&] { readConfigFile(file); });
}

TEST_F(ConfigFile, MissingFileIsNamed) {
  EXPECT_NE(errorOf([&] { readConfigFile(dir / "nope.cfg"); }).find("nope.cfg: cannot read"), std::string::npos);
}

TEST_F(ConfigFile, SchemaFillsDefaults) {
  const Settings s = applySchema(readConfigFile(write("behavior = \"k.xml\";")), kSchema, "optimizer 'ga'");
  EXPECT_EQ(s.integer("popSize"), 20);
  EXPECT_TRUE(s.flag("elitist"));
  EXPECT_EQ(s.text("behavior"), "k.xml");
  EXPECT_TRUE(s.at("slots").items().empty());
}

TEST_F(ConfigFile, UnknownKeySuggestsTheNearest) {
  const std::string file = write("behavior = \"k.xml\";\npopsize = 30;\n");
  EXPECT_EQ(errorOf([&] { applySchema(readConfigFile(file), kSchema, "optimizer 'ga'"); }),
            file + ":2: unknown setting 'popsize' for optimizer 'ga'; did you mean 'popSize'? "
                   "(known: popSize, pMutate, elitist, slots, behavior)");
}

TEST_F(ConfigFile, WrongTypeIsNamed) {
  const std::string file = write("behavior = \"k.xml\";\n\npopSize = \"many\";\n");
  EXPECT_EQ(errorOf([&] { applySchema(readConfigFile(file), kSchema, "x"); }),
            file + ":3: 'popSize' must be an integer, not a string (population size)");
}

TEST_F(ConfigFile, IntegerIsAcceptedForANumberButNotTheReverse) {
  EXPECT_DOUBLE_EQ(applySchema(readConfigFile(write("behavior=\"k\"; pMutate = 0;")), kSchema, "x").real("pMutate"), 0.0);
  EXPECT_NE(errorOf([&] { applySchema(readConfigFile(write("behavior=\"k\"; popSize = 3.5;")), kSchema, "x"); })
                .find("'popSize' must be an integer, not a number"),
            std::string::npos);
}

TEST_F(ConfigFile, OutOfRangeIsNamed) {
  EXPECT_NE(errorOf([&] { applySchema(readConfigFile(write("behavior=\"k\";\npMutate = 1.5;")), kSchema, "x"); })
                .find(":2: 'pMutate' is 1.5, outside [0, 1]"),
            std::string::npos);
}

TEST_F(ConfigFile, ListItemsAreTypeChecked) {
  EXPECT_NE(errorOf([&] { applySchema(readConfigFile(write("behavior=\"k\"; slots = (\"a\", 2);")), kSchema, "x"); })
                .find("'slots[1]' must be a string, not an integer"),
            std::string::npos);
}

TEST_F(ConfigFile, RequiredKeyIsAskedFor) {
  EXPECT_NE(errorOf([&] { applySchema(readConfigFile(write("popSize = 3;")), kSchema, "optimizer 'ga'"); })
                .find("optimizer 'ga' needs 'behavior' (the behaviour file)"),
            std::string::npos);
}

TEST_F(ConfigFile, RelativePathsAreRelativeToTheConfig) {
  const Settings s = readConfigFile(write("behavior = \"kicks/side.xml\"; abs = \"/x/y\";"));
  EXPECT_EQ(resolveConfigPath(s.at("behavior")), dir / "kicks/side.xml");
  EXPECT_EQ(resolveConfigPath(s.at("abs")), std::filesystem::path("/x/y"));
}

TEST_F(ConfigFile, AnAbsoluteIncludeWorksAndAMissingOneIsNamed) {
  const auto shared = test::writeConfig(dir, "shared.inc", "popSize = 4;\n");
  std::filesystem::create_directories(dir / "elsewhere");
  const Settings s = readConfigFile(test::writeConfig(dir / "elsewhere", "c.cfg", "@include \"" + shared + "\"\nname = \"x\";\n"));
  EXPECT_EQ(s.at("popSize").asInt(), 4);
  EXPECT_EQ(s.at("popSize").where.describe(), shared + ":1");
  const auto broken = test::writeConfig(dir, "b.cfg", "name = \"x\";\n@include \"/no/such/file.cfg\"\n");
  EXPECT_EQ(errorOf([&] { readConfigFile(broken); }),
            broken + ":2: cannot open the included file /no/such/file.cfg (an @include path is relative to the file that "
                     "includes it)");
}

TEST_F(ConfigFile, AnIncludeCycleNamesItsFiles) {
  test::writeConfig(dir, "a.inc", "@include \"b.inc\"\n");
  test::writeConfig(dir, "b.inc", "x = 1;\n@include \"a.inc\"\n");
  const std::string error = errorOf([&] { readConfigFile(test::writeConfig(dir, "top.cfg", "@include \"a.inc\"\n")); });
  EXPECT_NE(error.find("@include cycle: "), std::string::npos) << error;
  EXPECT_NE(error.find("a.inc -> "), std::string::npos) << error;
  EXPECT_NE(error.find("b.inc -> "), std::string::npos) << error;
}

TEST_F(ConfigFile, ASyntaxErrorInAnIncludedFileNamesThatFileAndLine) {
  test::writeConfig(dir, "bad.inc", "a = 1;\nb = ;\n");
  const std::string error = errorOf([&] { readConfigFile(test::writeConfig(dir, "top.cfg", "x = 1;\n@include \"bad.inc\"\n")); });
  EXPECT_EQ(error.rfind((dir / "bad.inc").string() + ":2: ", 0), 0u) << error;
}

TEST_F(ConfigFile, AnIncludedFileIsRelativeToTheIncludingOneAndNamedInErrors) {
  std::filesystem::create_directories(dir / "sub");
  test::writeConfig(dir / "sub", "shared.inc", "# shared\nbehaviour = \"walk.xml\";\npopSize = 1;\n");
  const Settings s = readConfigFile(test::writeConfig(dir / "sub", "c.cfg", "@include \"shared.inc\"\nname = \"x\";\n"));
  EXPECT_EQ(resolveConfigPath(s.at("behaviour")), dir / "sub" / "walk.xml");
  EXPECT_EQ(s.at("popSize").where.describe(), (dir / "sub" / "shared.inc").string() + ":3");
  EXPECT_EQ(s.at("name").where.describe(), (dir / "sub" / "c.cfg").string() + ":2");
}
