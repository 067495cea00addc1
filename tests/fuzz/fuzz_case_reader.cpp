// libFuzzer target: arbitrary bytes as a case file, read and validated against the full case
// schema, with arbitrary --set overrides taken from the input's tail.
//
// Contract under test: reading a case either succeeds or throws InputError (CaseError); any
// other exception, a crash, a sanitizer report or a hang is a bug. A successfully read case must
// also survive being written back and read again (config_writer.hpp's round-trip promise).
//
// Build and run (clang):  cmake --preset fuzz && cmake --build --preset fuzz --target
//   fuzz_case_reader && make fuzz
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "app/case_schema.hpp"
#include "core/config_reader.hpp"
#include "core/config_writer.hpp"
#include "core/error.hpp"

namespace {

// Splits the input at the first "\n--set\n": what follows, one override per line.
void split(std::string_view input, std::string_view& document,
           std::vector<std::string>& overrides) {
  constexpr std::string_view kMarker = "\n--set\n";
  const std::size_t at = input.find(kMarker);
  document = input.substr(0, at);
  if (at == std::string_view::npos) return;
  std::string_view rest = input.substr(at + kMarker.size());
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    overrides.emplace_back(rest.substr(0, end));
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view document;
  std::vector<std::string> overrides;
  split(input, document, overrides);
  const frazil::config::Schema& schema = frazil::app::case_schema();
  try {
    const frazil::config::ResolvedConfig config =
        frazil::config::read_case_text(schema, document, "fuzz.toml", overrides);
    // A valid case must round-trip through case.toml.
    const std::string written = frazil::config::to_toml(config);
    try {
      const frazil::config::ResolvedConfig again =
          frazil::config::read_case_text(schema, written, "written.toml");
      for (const frazil::config::ResolvedEntry* entry : config.entries()) {
        if (!(again.entry(entry->spec->full_name()).value == entry->value)) std::abort();
      }
    } catch (const frazil::InputError&) {
      std::abort();  // the writer produced a case the reader rejects
    }
  } catch (const frazil::InputError&) {
    // The expected outcome for invalid input.
  }
  return 0;
}
