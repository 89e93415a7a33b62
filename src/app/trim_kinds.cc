#include "ifd/app/trim_kinds.h"

#include <cmath>

#include "ifd/app/run_common.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/trim/helicopter_trim.h"
#include "ifd/trim/tentative.h"

namespace ifd {
namespace {

bool Finite(double value, const std::string& flag, std::string* error) {
  if (std::isfinite(value)) return true;
  *error =
      "--" + flag + "=" + FormatNumber(value) + ": must be a finite number";
  return false;
}

bool MakeLevel(const TrimRequest& r, SteadyCondition* condition,
               std::unique_ptr<Maneuver>*, std::string* error) {
  const double gamma_deg = r.options->gamma_deg;
  if (!Finite(gamma_deg, "gamma_deg", error)) return false;
  if (!(std::abs(gamma_deg) < 90)) {
    *error = "--gamma_deg=" + FormatNumber(gamma_deg) +
             ": must lie in (-90, 90) deg";
    return false;
  }
  // A helicopter flies straight at zero sideslip (its roll follows); an
  // airplane wings level.
  *condition = r.model->trim_profile().level_zero_sideslip
                   ? HelicopterLevelFlight(r.speed, gamma_deg * kDegree)
                   : LevelFlight(r.speed, gamma_deg * kDegree);
  return true;
}

// Hover at v = 0 exactly, nose at heading 0: only for a model whose law
// holds there (TrimProfile::hover).
bool MakeHover(const TrimRequest& r, SteadyCondition* condition,
               std::unique_ptr<Maneuver>*, std::string* error) {
  if (!r.model->trim_profile().hover) {
    *error = "--maneuver=hover: the force law of " + r.model->name() +
             " does not hold at zero airspeed (hover needs a helicopter, "
             "e.g. --aircraft=data/aircraft/bo105.yaml)";
    return false;
  }
  if (r.options->speed != 0) {
    *error = "--speed=" + FormatNumber(r.options->speed) +
             ": a hover has no speed (leave --speed out)";
    return false;
  }
  *condition = HelicopterHover(0.0);
  return true;
}

bool MakeTurn(const TrimRequest& r, SteadyCondition* condition,
              std::unique_ptr<Maneuver>*, std::string* error) {
  const RunOptions& o = *r.options;
  if (!Finite(o.bank_deg, "bank_deg", error) ||
      !Finite(o.turn_rate_deg_s, "turn_rate_deg_s", error) ||
      !Finite(o.load_factor, "load_factor", error)) {
    return false;
  }
  const int given =
      (o.bank_deg != 0) + (o.turn_rate_deg_s != 0) + (o.load_factor != 0);
  if (given != 1) {
    *error =
        "--maneuver=turn needs exactly one of --bank_deg, "
        "--turn_rate_deg_s, --load_factor";
    return false;
  }
  if (o.bank_deg != 0) {
    if (std::abs(o.bank_deg) >= 90) {
      *error = "--bank_deg=" + FormatNumber(o.bank_deg) +
               ": must lie in (-90, 90) deg";
      return false;
    }
    *condition = CoordinatedTurnFromBank(r.speed, o.bank_deg * kDegree);
  } else if (o.turn_rate_deg_s != 0) {
    // |Omega| V / g = tan(phi) < tan(89.9 deg): a bank short of 90 deg.
    const double tan_bank =
        std::abs(o.turn_rate_deg_s * kDegree) * r.speed / kStandardGravity;
    if (!(tan_bank < std::tan(89.9 * kDegree))) {
      *error = "--turn_rate_deg_s=" + FormatNumber(o.turn_rate_deg_s) +
               ": needs a bank of 90 deg or more at this speed";
      return false;
    }
    *condition = CoordinatedTurnFromRate(r.speed, o.turn_rate_deg_s * kDegree);
  } else {
    if (!(o.load_factor >= 1.0) || !(o.load_factor < 100.0)) {
      *error = "--load_factor=" + FormatNumber(o.load_factor) +
               ": must lie in [1, 100) for a level turn";
      return false;
    }
    *condition = CoordinatedTurnFromLoadFactor(r.speed, o.load_factor);
  }
  return true;
}

bool MakeSteadyRoll(const TrimRequest& r, SteadyCondition* condition,
                    std::unique_ptr<Maneuver>*, std::string* error) {
  const RunOptions& o = *r.options;
  if (!Finite(o.roll_rate_deg_s, "roll_rate_deg_s", error) ||
      !Finite(o.roll_deg, "roll_deg", error)) {
    return false;
  }
  *condition =
      SteadyRoll(r.speed, o.roll_rate_deg_s * kDegree, o.roll_deg * kDegree);
  return true;
}

// A registered maneuver's trim at --time.
bool MakeManeuverTrim(const TrimRequest& r, SteadyCondition* condition,
                      std::unique_ptr<Maneuver>* maneuver, std::string* error) {
  const RunOptions& o = *r.options;
  const ManeuverInfo* info = FindManeuver(o.maneuver);
  if (info == nullptr) {
    *error = "--maneuver=" + o.maneuver + ": unknown trim";
    return false;
  }
  if (!(o.period == 0 ||
        (o.period >= limits::kMinPeriod && o.period <= limits::kMaxPeriod))) {
    *error = "--period=" + FormatNumber(o.period) + ": must be 0 (the " +
             "maneuver's default) or a number in [" +
             FormatNumber(limits::kMinPeriod) + ", " +
             FormatNumber(limits::kMaxPeriod) + "] s";
    return false;
  }
  const double period = o.period > 0 ? o.period : info->default_period;
  if (!(o.time >= 0 && o.time <= period)) {
    *error = "--time=" + FormatNumber(o.time) + ": must lie in [0, " +
             FormatNumber(period) + "] s (the maneuver's period)";
    return false;
  }
  *maneuver = info->make(*r.model, period);
  if (!CheckManeuverSpeeds(**maneuver, error, r.model->trim_profile().hover))
    return false;
  *condition = SteadyConditionOf(**maneuver, o.time);
  return true;
}

const TrimKind kManeuverTrim = {
    "<maneuver>", "a registered maneuver's trim at --time", &MakeManeuverTrim};

}  // namespace

const std::vector<TrimKind>& TrimKinds() {
  static const std::vector<TrimKind> table = {
      {"level",
       "straight flight at --gamma_deg: wings level (an airplane) or zero "
       "sideslip (a helicopter)",
       &MakeLevel},
      {"hover", "hover at heading 0, v = 0 exactly (a helicopter)", &MakeHover},
      {"turn",
       "coordinated level turn at one of --bank_deg, --turn_rate_deg_s, "
       "--load_factor",
       &MakeTurn},
      {"steady_roll", "steady roll at --roll_rate_deg_s, at --roll_deg",
       &MakeSteadyRoll},
  };
  return table;
}

const TrimKind* FindTrimKind(const std::string& name) {
  if (const TrimKind* kind = FindByName(TrimKinds(), name)) return kind;
  return FindManeuver(name) != nullptr ? &kManeuverTrim : nullptr;
}

std::string TrimKindNames() {
  return NamesOf(TrimKinds()) + ", " + ManeuverNames();
}

}  // namespace ifd
