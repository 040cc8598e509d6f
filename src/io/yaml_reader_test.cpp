#include "io/yaml_reader.h"

#include <gtest/gtest.h>

namespace stokeslux {
namespace {

TEST(Override, ParsesKeyAndValue) {
  const Override o = parse_override("materials.wall.ior=0.96+6.69i");
  EXPECT_EQ(o.key, "materials.wall.ior");
  EXPECT_EQ(o.value, "0.96+6.69i");
  EXPECT_EQ(parse_override("a=b=c").value, "b=c");
  EXPECT_THROW(parse_override("novalue"), InputError);
  EXPECT_THROW(parse_override("=1"), InputError);
}

TEST(Override, AppliesToMapsAndLists) {
  YAML::Node root = YAML::Load("a: {b: 1}\nl: [{x: 1}, {x: 2}]\n");
  apply_override(root, {"a.b", "2"});
  apply_override(root, {"l.1.x", "5"});
  apply_override(root, {"new.deep.key", "[1, 2]"});
  EXPECT_EQ(root["a"]["b"].as<int>(), 2);
  EXPECT_EQ(root["l"][1]["x"].as<int>(), 5);
  EXPECT_EQ(root["l"][0]["x"].as<int>(), 1);
  EXPECT_EQ(root["new"]["deep"]["key"].size(), 2u);
  EXPECT_THROW(apply_override(root, {"l.x", "1"}), InputError);
  EXPECT_THROW(apply_override(root, {"l.7", "1"}), InputError);
  EXPECT_THROW(apply_override(root, {"a.b.c", "1"}), InputError);
  EXPECT_THROW(apply_override(root, {"a..b", "1"}), InputError);
  EXPECT_THROW(apply_override(root, {"a.b", "[1, "}), InputError);
  // A negative index is named as given, not wrapped to 2^64 - 1.
  try {
    apply_override(root, {"l.-1.x", "1"});
    ADD_FAILURE() << "l.-1 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("got '-1'"), std::string::npos) << e.what();
  }
}

TEST(YamlReader, ReportsTheOverrideThatSuppliedAValue) {
  const YamlReader r("f.yaml", {{"a.b", "x"}});
  const YAML::Node n = YAML::Load("{b: x}");
  try {
    r.number(n["b"], "a.b");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set a.b=x: a.b: expected a number", 0), 0u)
        << e.what();
  }
  try {
    r.number(n["b"], "other");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.yaml:1:5: other:", 0), 0u) << e.what();
  }
}

TEST(YamlReader, Integers) {
  const YamlReader r("f.yaml", {});
  EXPECT_EQ(r.integer(YAML::Load("1e6"), "n", 1, 10000000), 1000000u);
  EXPECT_THROW(r.integer(YAML::Load("2.5"), "n", 1, 10), InputError);
  EXPECT_THROW(r.integer(YAML::Load("11"), "n", 1, 10), InputError);
}

}  // namespace
}  // namespace stokeslux
