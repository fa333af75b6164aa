// tree_text, what the resume key hashes of a run's config: the same for the same tree however it is
// written (comments, flow or block style, spacing), different for any other key, value, tag or shape.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "resume_key.hpp"

using ntrailer::tree_text;

namespace {
std::string of(const char* yaml) { return tree_text(YAML::Load(yaml)); }
}  // namespace

TEST(ResumeKey, TheTreeTextIgnoresLayoutAndComments) {
  EXPECT_EQ(of("a: 1\nb: {c: [x, y]}\n"), of("# comment\na:   1   # one\nb:\n  c:\n    - x\n    - y\n"));
}

TEST(ResumeKey, TheTreeTextTellsValuesTagsAndShapesApart) {
  const std::string base = of("a: 1\nb: [x, y]\n");
  for (const char* other : {"a: 2\nb: [x, y]\n", "a: '1'\nb: [x, y]\n", "a: 1\nb: [x]\n", "a: 1\nb: [x, y, z]\n",
                            "a: 1\nb: 'x, y'\n", "a: 1\nb: {x: y}\n", "a: 1\nc: [x, y]\n", "a: 1\nb: [x, y]\nd: ~\n",
                            "a: 1\nb: [xy]\n", "a: 1\nb: [x y]\n", "b: [x, y]\na: 1\n"})
    EXPECT_NE(of(other), base) << other;
}
