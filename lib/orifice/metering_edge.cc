#include "orifice/metering_edge.h"

#include <array>

namespace valvemap {
namespace {

struct EdgeSpec {
  MeteringEdge edge;
  const char* name;
  const char* path;
  Role high;  // dP = high - low
  Role low;
  OrificeBranch branch;
  CylinderSide side;  // at the work port
};

constexpr std::array<EdgeSpec, 4> kEdges = {{
    {MeteringEdge::kPA, "PA", "P->A", Role::kSupply, Role::kPressureA, OrificeBranch::kPositive, CylinderSide::kBlank},
    {MeteringEdge::kAT, "AT", "A->T", Role::kPressureA, Role::kTank, OrificeBranch::kNegative, CylinderSide::kBlank},
    {MeteringEdge::kPB, "PB", "P->B", Role::kSupply, Role::kPressureB, OrificeBranch::kNegative, CylinderSide::kRod},
    {MeteringEdge::kBT, "BT", "B->T", Role::kPressureB, Role::kTank, OrificeBranch::kPositive, CylinderSide::kRod},
}};

const EdgeSpec& Spec(MeteringEdge edge) { return kEdges[static_cast<std::size_t>(edge)]; }

}  // namespace

std::string ToString(MeteringEdge edge) { return Spec(edge).name; }

Expected<MeteringEdge> MeteringEdgeFromString(const std::string& text) {
  for (const EdgeSpec& spec : kEdges) {
    if (text == spec.name) return spec.edge;
  }
  return UsageError("expected edge PA, AT, PB or BT, found \"" + text + "\"");
}

std::string FlowPath(MeteringEdge edge) { return Spec(edge).path; }

std::string PressureDropFormula(MeteringEdge edge) {
  return std::string(ToString(Spec(edge).high)) + " - " + std::string(ToString(Spec(edge).low));
}

OrificeBranch OpeningBranch(MeteringEdge edge) { return Spec(edge).branch; }

CylinderSide WorkPortSide(MeteringEdge edge) { return Spec(edge).side; }

Expected<EdgeFlowSign> SelectMeteringEdge(MeteringEdge edge, Recording* recording) {
  const EdgeSpec& spec = Spec(edge);
  const Column* high = recording->Find(spec.high);
  const Column* low = recording->Find(spec.low);
  if (high == nullptr || low == nullptr) {
    std::string missing;
    for (const Role role : {spec.high, spec.low}) {
      if (!recording->Has(role)) missing += (missing.empty() ? "" : " and ") + std::string(ToString(role));
    }
    std::string headers;
    for (const Column& column : recording->columns) headers += (headers.empty() ? "" : ", ") + column.header;
    return BadInput(recording->source + ": --edge " + spec.name + ": expected columns for roles " +
                    std::string(ToString(spec.high)) + " and " + std::string(ToString(spec.low)) +
                    " (dP = " + PressureDropFormula(edge) + " across " + spec.path + "), missing " + missing +
                    "; headers found: " + headers);
  }
  Column dp;
  dp.name = "dp_" + std::string(spec.name);
  dp.header = dp.name + " = " + PressureDropFormula(edge);
  dp.unit = SiUnit(Quantity::kPressure);
  dp.role = Role::kPressureDrop;
  dp.field = high->field;  // located at the high-side pressure's cell
  dp.values.resize(recording->rows);
  for (std::size_t i = 0; i < recording->rows; ++i) dp.values[i] = high->values[i] - low->values[i];
  for (Column& column : recording->columns) {
    if (column.role == Role::kPressureDrop) column.role.reset();
  }
  recording->columns.push_back(std::move(dp));

  // The edge's flow sign on its open side is that of most readings (a signed meter at the work
  // port reads a meter-out edge's flow negative).
  EdgeFlowSign result;
  const double opening_sign = spec.branch == OrificeBranch::kPositive ? 1.0 : -1.0;
  const Column* spool = recording->Find(Role::kSpool);
  Column* flow = nullptr;
  for (Column& column : recording->columns) {
    if (column.role == Role::kFlow) flow = &column;
  }
  if (spool == nullptr || flow == nullptr) return result;
  const auto open = [&](std::size_t i) { return opening_sign * spool->values[i] > 0.0 && flow->values[i] != 0.0; };
  std::size_t negative = 0, positive = 0;
  for (std::size_t i = 0; i < recording->rows; ++i) {
    if (open(i)) ++(flow->values[i] < 0.0 ? negative : positive);
  }
  result.negated = negative > positive;
  for (std::size_t i = 0; i < recording->rows; ++i) {
    if (open(i) && (flow->values[i] < 0.0) != result.negated) {
      flow->values[i] = 0.0;
      ++result.against_edge;
    }
  }
  if (result.negated) {
    for (double& q : flow->values) q = -q;
  }
  return result;
}

}  // namespace valvemap
