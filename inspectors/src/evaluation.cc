#include "steadymap/inspectors/evaluation.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace steadymap {

std::string evaluation_to_json(const EvaluationResult& r) {
  nlohmann::json j = {{"estimates", r.estimates},          {"associated", r.associated},
                      {"ate_rmse", r.ate_rmse},            {"ate_mean", r.ate_mean},
                      {"ate_max", r.ate_max},              {"ate_rmse_converged", r.ate_rmse_converged},
                      {"ate_xy_rmse", r.ate_xy_rmse},      {"ate_xy_rmse_converged", r.ate_xy_rmse_converged},
                      {"rpe_rmse", r.rpe_rmse},            {"rpe_yaw_rmse", r.rpe_yaw_rmse},
                      {"converged", r.converged},          {"convergence_time", r.convergence_time}};
  return j.dump(2);
}

std::string evaluation_to_text(const EvaluationResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "associated %zu of %zu estimates\nATE RMSE %.4f m (mean %.4f, max %.4f)\nATE xy RMSE %.4f m\n"
                "RPE RMSE %.4f m, %.5f rad\nconverged %s%s\n",
                r.associated, r.estimates, r.ate_rmse, r.ate_mean, r.ate_max, r.ate_xy_rmse, r.rpe_rmse, r.rpe_yaw_rmse,
                r.converged ? "yes" : "no",
                r.converged ? (" after " + std::to_string(r.convergence_time) + " s; ATE RMSE from then " +
                               std::to_string(r.ate_rmse_converged) + " m (xy " + std::to_string(r.ate_xy_rmse_converged) + " m)")
                                  .c_str()
                            : "");
  return buf;
}

}  // namespace steadymap
