// docs/output.md's table of snapshot arrays is the one the code prints from the particle
// store's field list (io/snapshot_fields.hpp): the two cannot drift apart.
#include <gtest/gtest.h>

#include <string>

#include "io/snapshot_fields.hpp"
#include "support/scene_run.hpp"

namespace bsph {
namespace {

// The doc's table: the lines between the two markers.
std::string doc_table(const std::string& doc) {
  const std::string begin = "<!-- snapshot arrays: printed by snapshot_fields_markdown() -->\n", end = "<!-- end -->";
  const auto a = doc.find(begin), b = doc.find(end, a);
  if (a == std::string::npos || b == std::string::npos) return "(no table between the markers)";
  return doc.substr(a + begin.size(), b - a - begin.size());
}

TEST(OutputDoc, SnapshotArrayTableIsTheFieldList) {
  const std::string doc = test::read_text(test::source_path("docs/output.md"));
  EXPECT_EQ(doc_table(doc), snapshot_fields_markdown()) << "docs/output.md, \"Snapshot arrays\", should read:\n"
                                                        << snapshot_fields_markdown();
  // The check fires for a doc that lacks a row.
  std::string stale = doc;
  stale.erase(stale.find("| `omega`"), stale.find('\n', stale.find("| `omega`")) - stale.find("| `omega`") + 1);
  EXPECT_NE(doc_table(stale), snapshot_fields_markdown());
}

}  // namespace
}  // namespace bsph
