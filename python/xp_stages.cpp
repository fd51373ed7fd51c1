#include "xp_stages.h"

#include "core/error.h"
#include "env/observation.h"
#include "xp/action_propagator.h"

namespace py = pybind11;

namespace xpmarl {

PythonDecisionPolicy::PythonDecisionPolicy(py::object policy, int observation_size, std::vector<std::string> names)
    : policy_(std::move(policy)), observation_size_(observation_size), names_(std::move(names)) {
  if (!PyCallable_Check(policy_.ptr())) throw py::type_error("policy: expected a callable policy(rows, agents)");
}

Eigen::MatrixX2d PythonDecisionPolicy::act(const ObservationBatch& rows, const std::vector<int>& agents) {
  const py::ssize_t k = rows.rows(), w = rows.cols();
  py::array_t<float> batch({k, w});
  float* data = batch.mutable_data();
  for (py::ssize_t r = 0; r < k; ++r)
    for (py::ssize_t c = 0; c < w; ++c) data[r * w + c] = static_cast<float>(rows(r, c));
  py::list who;
  for (int a : agents) who.append(names_.empty() ? py::object(py::int_(a)) : py::object(py::str(names_.at(a))));
  const auto answer = py::array_t<double, py::array::forcecast>::ensure(policy_(batch, who));
  if (!answer || answer.ndim() != 2 || answer.shape(0) != k || answer.shape(1) != 2)
    throw py::value_error("policy: expected actions of shape (" + std::to_string(k) + ", 2) for " +
                          std::to_string(k) + " rows");
  Eigen::MatrixX2d out(k, 2);
  for (py::ssize_t r = 0; r < k; ++r) out.row(r) << answer.at(r, 0), answer.at(r, 1);
  return out;
}

PropagationOutcome propagateWithPython(const ObservationBatch& base, const std::vector<ObservedNeighbours>& neighbours,
                                       const std::vector<int>& rank, PythonDecisionPolicy& policy, bool sequential) {
  if (base.cols() != kObservationSize && base.cols() != kXpObservationSize)
    throw Error("observations: expected " + std::to_string(kObservationSize) + " or " +
                std::to_string(kXpObservationSize) + " values per agent, got " + std::to_string(base.cols()));
  ObservationBatch wide = ObservationBatch::Zero(base.rows(), kXpObservationSize);
  wide.leftCols(kObservationSize) = base.leftCols(kObservationSize);
  PropagationResult r = sequential ? propagateSequential(wide, neighbours, rank, policy)
                                   : propagateLevelBatched(wide, neighbours, rank, policy);
  return {std::move(r.actions), std::move(r.observations)};
}

}  // namespace xpmarl
