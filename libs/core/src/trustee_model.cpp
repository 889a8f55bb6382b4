#include "trustalloc/core/trustee_model.hpp"

#include "trustalloc/core/natural_update.hpp"

namespace trustalloc {

TrustModelSpec TrustModelSpec::artificial_learned(int bins) {
  TrustModelSpec s;
  s.update = UpdateRule::Fit;
  s.bins = bins;
  return s;
}

TrustModelSpec TrustModelSpec::natural_trust(NaturalTrustParams params) {
  TrustModelSpec s;
  s.update = UpdateRule::Natural;
  s.form = TrustForm::Natural;
  s.natural = std::move(params);
  return s;
}

double trust_of(const TrustModelSpec& spec, const Bounds& bounds, const Vector& requirements) {
  switch (spec.form) {
    case TrustForm::Step:
      return trust_step(bounds, requirements);
    case TrustForm::Logistic:
      return trust_logistic(bounds, requirements, spec.beta);
    case TrustForm::Natural:
      return trust_natural(bounds, requirements, spec.natural);
  }
  return 0.0;
}

TrusteeModel::TrusteeModel(Bounds initial, TrustModelSpec spec)
    : spec_(std::move(spec)), bounds_(std::move(initial)) {
  if (spec_.update == UpdateRule::Fit || spec_.update == UpdateRule::Adam) {
    bins_.emplace(bounds_.dimensions(), spec_.bins);
  }
}

double TrusteeModel::trust(const Vector& requirements) const {
  return trust_of(spec_, bounds_, requirements);
}

void TrusteeModel::observe(const Vector& requirements, bool success) {
  ++observations_;
  switch (spec_.update) {
    case UpdateRule::None:
      return;
    case UpdateRule::Natural:
      natural_update(bounds_, requirements, success);
      return;
    case UpdateRule::Fit: {
      bins_->add(requirements, success);
      // Warm start from the current belief: one outcome moves the optimum little. The restart
      // from the prior guards against a warm start stuck where a later outcome changed the
      // best piece.
      FitResult fit = fit_bounds(*bins_, bounds_);
      bounds_ = std::move(fit.bounds);
      loss_ = fit.loss;
      return;
    }
    case UpdateRule::Adam: {
      bins_->add(requirements, success);
      FitResult fit = adam_fit(*bins_, spec_.adam, &bounds_);
      bounds_ = std::move(fit.bounds);
      loss_ = fit.loss;
      return;
    }
  }
}

}  // namespace trustalloc
