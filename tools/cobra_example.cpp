// cobra_example: writes a procedural animation (a waving sheet) as PC2 + OBJ, so the tools can be tried without data.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cobra/cobra.hpp"
#include "procedural_animation.hpp"
#include "tool_support.hpp"

using namespace cobra;

int main(int argc, char** argv) {
  CLI::App app{"cobra_example: write a procedural waving-sheet animation as OUT.pc2 and OUT.obj.\n"
               "Exit codes: 0 success, 1 I/O error, 2 bad usage or output exists (use -f)."};
  std::string output = "example";
  procedural::SheetOptions sheet;
  sheet.columns = 60, sheet.rows = 40, sheet.frames = 120, sheet.components = 2;
  bool force = false;
  app.add_option("-o,--output", output, "output name without extension (default: example)");
  app.add_option("--frames", sheet.frames, "number of frames")->check(CLI::PositiveNumber);
  app.add_option("--columns", sheet.columns, "sheet columns")->check(CLI::Range(2u, 4096u));
  app.add_option("--rows", sheet.rows, "sheet rows")->check(CLI::Range(2u, 4096u));
  app.add_flag("-f,--force", force, "overwrite existing output files");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? tools::kExitOk : tools::kExitUsage;
  }
  return tools::run_tool("cobra_example", [&] {
    tools::refuse_to_overwrite(output + ".pc2", force);
    tools::refuse_to_overwrite(output + ".obj", force);
    Animation a = procedural::make_sheet_animation(sheet);
    write_animation(output + ".pc2", a, output + ".obj");
    std::fprintf(stderr, "wrote %s.pc2 and %s.obj: %u frames x %u vertices, %zu triangles\n", output.c_str(),
                 output.c_str(), a.frames, a.vertices, a.triangles.size());
    return tools::kExitOk;
  });
}
