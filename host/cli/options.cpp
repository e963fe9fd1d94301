#include "cli/options.h"

#include "complex/trusted_file.h"

#include <iostream>
#include <map>

#include "files/error.h"

namespace hs::cli {

CLI::Option* add_backend_option(CLI::App* cmd, Backend& backend) {
  static const std::map<std::string, Backend> names{
      {"auto", Backend::Auto}, {"opencl", Backend::OpenCL}, {"serial", Backend::Serial}};
  backend = Backend::Auto;
  return cmd->add_option("--backend", backend,
                         "auto (each slice on the faster path for its size: serial for small sections, else "
                         "OpenCL; the output's backend names the path that ran), opencl (PoCL on the CPU by "
                         "default) or serial")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->default_str("auto");
}

CLI::Option* add_hue_option(CLI::App* cmd, HueMode& hue) {
  static const std::map<std::string, HueMode> names{
      {"auto", HueMode::Auto}, {"routed", HueMode::Routed}, {"vertex", HueMode::Vertex}};
  return cmd->add_option("--hue", hue,
                         "auto (vertex where the complex has the immersion's exact 4-normals, else routed), routed "
                         "(4-normals gathered around the edge) or vertex (the paper's: vertex 4-normals interpolated)")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->default_str("auto");
}

void print_json(const nlohmann::ordered_json& j) {
  // Every object names the schema it follows (docs/schema.json), first.
  if (j.is_object() && !j.contains("schema")) {
    nlohmann::ordered_json with = {{"schema", kJsonSchema}};
    for (auto it = j.begin(); it != j.end(); ++it) with[it.key()] = it.value();
    std::cout << with.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
    return;
  }
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
}

void check_every_value(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (o->get_type_size() == 0) continue;  // a flag
    const std::string type = o->get_type_name();
    o->check(CLI::Validator([type](std::string& v) { return value_problem(type, v); }, "", "value"));
  }
  for (CLI::App* sub : app.get_subcommands({})) check_every_value(*sub);
}

CLI::Option* add_revalidate_option(CLI::App* cmd) {
  return cmd->add_flag_callback(
      "--revalidate",
      [] {
        TrustPolicy p = trust_policy();
        p.revalidate = true;
        set_trust_policy(p);
      },
      "validate the complex file in full even if these bytes were validated before (the cache of validated files)");
}

}  // namespace hs::cli
