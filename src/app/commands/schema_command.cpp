// frazil schema [--markdown]
//
// Prints every case-file key with type, unit, default, allowed values and description; with
// --markdown, the text of docs/case-format.md.
#include <memory>

#include "app/case_schema.hpp"
#include "app/commands/commands.hpp"
#include "core/config_doc.hpp"

namespace frazil::app {

void add_schema_command(CLI::App& app, const CommandContext& context) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("schema", "Print every case-file key (the case format)");
  command->add_flag("--markdown", *markdown, "Print docs/case-format.md (Markdown)");
  command->callback([markdown, &context] {
    context.out << (*markdown ? config::schema_markdown(case_schema(), kRegenerateCaseFormat)
                              : config::schema_text(case_schema()));
  });
}

}  // namespace frazil::app
