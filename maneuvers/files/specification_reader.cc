#include "ifd/maneuvers/files/specification_reader.h"

#include <algorithm>
#include <string>
#include <vector>

#include "ifd/core/text.h"

namespace ifd {
namespace {

// limits: all, none or a list of control names, each with control_limits
// in the aircraft file.
void ReadLimits(const AircraftModel& aircraft, const YamlEntry& entry,
                YamlReader* r, Specification* spec) {
  std::vector<std::string> names;
  for (const ControlInfo& c : aircraft.controls()) names.push_back(c.name);
  const YAML::Node& node = entry.value;
  if (node.IsScalar() && (node.Scalar() == "all" || node.Scalar() == "none")) {
    spec->limits.fill(node.Scalar() == "all");
  } else if (node.IsSequence() && node.size() > 0) {
    for (const YAML::Node& item : node) {
      const std::string name = item.IsScalar() ? item.Scalar() : "?";
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        r->Fail(item.Mark(), "limits",
                "unknown control '" + name + "' of " + aircraft.name() +
                    " (known: " + Join(names) + ")");
      } else {
        spec->limits[it - names.begin()] = true;
      }
    }
  } else {
    r->Fail(entry.key_mark, "limits",
            "must be all, none or a list of controls (" + Join(names) + ")");
  }
  for (int k = 0; k < kNumControls; ++k) {
    if (spec->limits[k] && !aircraft.controls()[k].limited()) {
      r->Fail(entry.key_mark, "limits",
              "the aircraft file of " + aircraft.name() +
                  " gives no control_limits for " + names[k]);
      break;
    }
  }
}

void ReadForm(const YamlEntries& top, const YAML::Mark& top_mark, YamlReader* r,
              Specification* spec) {
  std::string form;
  if (!r->ReadString(top, top_mark, "", "form", &form)) return;
  if (form == "soft") {
    spec->form = SpecificationForm::kSoft;
  } else if (form != "nominal") {
    r->Fail(top.at("form").key_mark, "form",
            "must be nominal or soft, got '" + form + "'");
  }
}

// The section `key` (regularization, regularization_rate): per control its
// key of `keys` with a reference in display units, into *references [SI];
// a term of the soft form only.
void ReadRegularization(const AircraftModel& aircraft, const YamlEntries& top,
                        const YAML::Mark& top_mark, const std::string& key,
                        const std::vector<std::string>& keys, YamlReader* r,
                        const Specification& spec,
                        std::array<double, kNumControls>* references) {
  YamlEntries e;
  YAML::Mark mark;
  if (r->ReadSection(top, top_mark, "", key, keys, &e, &mark)) {
    for (int k = 0; k < kNumControls; ++k) {
      if (!e.count(keys[k])) continue;
      double ref = 0;
      r->ReadBounded(e, mark, key, keys[k], 0.0, true, &ref, 1e6);
      (*references)[k] = ref * aircraft.controls()[k].display_scale;
    }
  }
  if (spec.form != SpecificationForm::kSoft && !spec.any_limits()) {
    r->Fail(top.at(key).key_mark, key,
            "is a term of the soft form only (form: soft, or limits)");
  }
}

}  // namespace

void ReadSpecification(const AircraftModel& aircraft, const YamlEntries& top,
                       const YAML::Mark& top_mark, YamlReader* reader,
                       Specification* spec, int* regularized) {
  if (top.count("limits")) {
    ReadLimits(aircraft, top.at("limits"), reader, spec);
  }
  if (top.count("form")) ReadForm(top, top_mark, reader, spec);
  std::vector<std::string> keys, rate_keys;
  for (const ControlInfo& c : aircraft.controls()) {
    keys.push_back(c.LimitKey());
    rate_keys.push_back(c.LimitKey() + "_s");
  }
  if (top.count("regularization")) {
    ReadRegularization(aircraft, top, top_mark, "regularization", keys, reader,
                       *spec, &spec->regularization);
  }
  if (top.count("regularization_rate")) {
    ReadRegularization(aircraft, top, top_mark, "regularization_rate",
                       rate_keys, reader, *spec, &spec->rate_regularization);
  }
  *regularized = 0;
  for (int k = 0; k < kNumControls; ++k) {
    *regularized +=
        spec->regularization[k] > 0.0 || spec->rate_regularization[k] > 0.0;
  }
}

}  // namespace ifd
