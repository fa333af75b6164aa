// The results schema: summary.json from the field table, valid JSON whatever the name holds.
#include <gtest/gtest.h>

#include <set>

#include "summary_schema.hpp"

using namespace ntrailer;

TEST(SummarySchema, FieldNamesAreUniqueAndTheTableFieldsHaveFormats) {
  std::set<std::string> names;
  for (const SummaryField& f : summary_fields()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_NE(std::string(f.doc), "");
    if (f.type == FieldType::RealList) {
      EXPECT_FALSE(f.column) << f.name << ": a list is no column";
    }
  }
  for (const char* n : {"status", "termination", "detail.time", "e_norm_tail_max", "steps", "controller_step_median_s",
                        "controller_step_max_s", "wall_s"})
    EXPECT_TRUE(names.count(n)) << n;
}

// Issue 10, defect 14: control characters in the name give valid JSON that reads back the same.
TEST(SummarySchema, ControlCharactersInTheNameStayValidJson) {
  RunSummary s;
  s.beta_final = {0.1, NAN};
  const std::string name = std::string("a\"b\\c\nd\te\x01f") + '\0' + "g";
  const auto j = nlohmann::json::parse(summary_json(s, name));
  EXPECT_EQ(j["name"], name);
  EXPECT_TRUE(j["beta_final"][1].is_null());  // not finite: null
  EXPECT_TRUE(j["e_norm_tail_max"].is_null());
}

TEST(SummarySchema, TerminationAndDetailAreStructured) {
  RunSummary s;
  s.status = "jack-knife: |beta_2| = 1.6 > 1.5 at t = 3 s";
  s.termination = Termination::JackKnife;
  s.detail = {3.0, 2, std::nullopt, 1.6, std::nullopt};
  s.steps = 3000;
  const auto j = nlohmann::json::parse(summary_json(s, "x"));
  EXPECT_EQ(j["termination"], "jack_knife");
  EXPECT_EQ(j["status"], s.status);
  EXPECT_EQ(j["detail"], (nlohmann::json{{"time", 3.0}, {"joint", 2}, {"value", 1.6}}));
  EXPECT_TRUE(j["steps"].is_number_integer());
  for (const SummaryField& f : summary_fields())  // what field_value reads is what was written
    EXPECT_EQ(field_value(j, f), f.value(s, "x")) << f.name;
  EXPECT_EQ(nlohmann::ordered_json::parse(summary_json(s, "x")).begin().key(), "name");  // schema order
}

TEST(SummarySchema, SimulatedTellsBatchFailuresApart) {
  for (const char* t : {"ok", "jack_knife", "divergence", "non_finite", "plugin_error", "time_limit"})
    EXPECT_TRUE(simulated(t)) << t;
  for (const char* t : {kInvalidInput, kCrashed, kError}) EXPECT_FALSE(simulated(t)) << t;
}

TEST(SummarySchema, MarkdownEscapesPipes) {
  const std::string md = results_schema_markdown();
  EXPECT_NE(md.find("| `e_norm_tail_max` | real |"), std::string::npos);
  EXPECT_NE(md.find("max \\|β_i\\|"), std::string::npos);
}
