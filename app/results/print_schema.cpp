// ntrailer_results_schema: prints the results schema's field reference (Markdown), the text that
// docs/results.md holds between its "results-schema" markers.
#include <iostream>

#include "summary_schema.hpp"

int main() {
  std::cout << ntrailer::results_schema_markdown();
  return 0;
}
