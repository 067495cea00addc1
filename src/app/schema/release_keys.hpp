#pragma once
// The keys of a release of ice particles that [injection] (the built-in channel) and
// [injector.<name>] (any mesh) share: the ice, the radii and when the release stops.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_release_keys(config::SectionBuilder& s);

}  // namespace frazil::app::schema
