// Writing generated files into a directory (see des/codegen/codegen.h) through the one
// owner of output directories, under the rule of generated files: their first line holds
// kGeneratedMarker. O(total size) plus one line per old file.

#include <ostream>

#include "des/codegen/codegen.h"
#include "des/support/output_directory.h"

namespace des {

void write_generated_files(const std::string& directory, const std::vector<GeneratedFile>& files) {
  std::vector<std::string> names;
  for (const GeneratedFile& file : files) names.push_back(file.name);
  OutputDirectory output(directory, OutputOwnership::marked(std::string(kGeneratedMarker), names));
  for (const GeneratedFile& file : files)
    output.write(file.name, [&](std::ostream& out) { out << file.text; });
  output.commit();
}

}  // namespace des
