// hyperslice info / validate: what a complex file holds, and whether it is a valid complex.
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "files/error.h"
#include "jobs/info_job.h"

namespace hs::cli {

namespace {

struct FileArgs {
  std::string file;
  bool json = false;
  bool selfcheck = false;  // info: also run the self-check (embedded or immersed)
  Backend backend = Backend::Auto;
};

// With --json a file that cannot be read still gives one object: valid false, the error.
template <class F>
auto or_report(const FileArgs& a, F&& f) {
  try {
    return f();
  } catch (const FileError& e) {
    if (!a.json) throw;
    print_json(unreadable_json(a.file, e.what()));
    throw ExitStatus{1};
  }
}

void run_info(const FileArgs& a) {
  const ComplexSummary s = or_report(a, [&] { return summarize_complex(a.file, a.selfcheck, a.backend); });
  if (a.json) print_json(to_json(s));
  else std::cout << describe(s);
  if (!s.validation.ok) throw ExitStatus{1};
}

void run_validate(const FileArgs& a) {
  const ComplexFile f = or_report(a, [&] { return ComplexFile::open(a.file); });
  std::optional<Validation> remembered = remembered_validation(f);
  const Validation v = remembered ? *remembered : or_report(a, [&] { return validate(f.arrays()); });
  if (!remembered) remember_validation(f, v);
  if (a.json) {
    print_json(validation_json(a.file, v));
    if (!v.ok) throw ExitStatus{1};
  } else if (v.ok) {
    std::cout << a.file << ": valid (" << v.topology.tets << " tetrahedra, closed "
              << (v.topology.closed ? "yes" : "no") << ", Euler characteristic " << v.topology.euler << ")"
              << (remembered ? "; validated before (these bytes: the cache of validated files; --revalidate checks again)" : "")
              << "\n";
  }
  if (!v.ok) throw FileError(a.file, "invalid: " + v.error);
}

struct UpgradeArgs {
  std::string file, output;
  bool json = false;
};

void run_upgrade(const UpgradeArgs& a) {
  const UpgradeReport r = upgrade_complex_file(a.file, a.output);
  if (a.json) print_json(to_json(r));
  else std::cout << describe(r) << "\n";
}

}  // namespace

void add_upgrade_command(CLI::App& app) {
  auto a = std::make_shared<UpgradeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "upgrade", "Rewrite a complex file in the current format (version " + std::to_string(kComplexFileVersion) +
                     "), in place or to -o; the complex is unchanged");
  cmd->add_option("file", a->file, "complex file of any version this build reads")->required();
  cmd->add_option("-o,--output", a->output, "write here instead of replacing FILE");
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] { run_upgrade(*a); });
}

void add_info_command(CLI::App& app) {
  auto a = std::make_shared<FileArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Summarize a complex file (counts, topology, memory); exit 1 when it is not a valid complex");
  cmd->add_option("file", a->file, "complex file written by 'hyperslice mesh'")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_flag("--selfcheck", a->selfcheck, "also say whether the complex is embedded or immersed (embedded: true|false)");
  add_revalidate_option(cmd);
  add_backend_option(cmd, a->backend);
  cmd->callback([a] { run_info(*a); });
}

void add_validate_command(CLI::App& app) {
  auto a = std::make_shared<FileArgs>();
  CLI::App* cmd = app.add_subcommand("validate", "Check every invariant of a complex file; exit 1 on the first broken one");
  cmd->add_option("file", a->file, "complex file")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  add_revalidate_option(cmd);
  cmd->callback([a] { run_validate(*a); });
}

}  // namespace hs::cli
