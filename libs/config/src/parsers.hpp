#pragma once
// Parsers shared by the loaders of libs/config (scenarios, negotiation scripts).

#include "trustalloc/config/deployment.hpp"
#include "trustalloc/config/yaml_node.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/trustee_model.hpp"

namespace trustalloc::config::detail {

/// A trust block merged over `spec`: only the keys present change.
TrustModelSpec parse_trust(const YamlNode& node, int n, TrustModelSpec spec);
/// A fixed belief read with the step form, natural parameters β = 50, ζ = 1.
TrustModelSpec default_trust(int n);
/// A `negotiation:` map (enabled unless it says otherwise).
negotiation::Settings parse_negotiation(const YamlNode& node);
/// A `faults:` list, its targets checked against `agents`.
std::vector<FaultSpec> parse_faults(const YamlNode& node, const std::vector<AgentSpec>& agents);
/// The `adversaries:` list (docs/scenarios.md): {kind: intruder|impostor, as: ID, victim: ID, at:
/// S, for: S}.
std::vector<AdversarySpec> parse_adversaries(const YamlNode& node,
                                             const std::vector<AgentSpec>& agents);

/// A `security:` map ({credentials: DIR}); a relative DIR is relative to `base_dir` (the
/// scenario file's directory).
SecuritySpec parse_security(const YamlNode& node, const std::string& base_dir);

}  // namespace trustalloc::config::detail
