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
    : spec_(std::move(spec)), initial_(initial), bounds_(std::move(initial)) {
  if (spec_.update == UpdateRule::Fit || spec_.update == UpdateRule::Adam) {
    bins_.emplace(bounds_.dimensions(), spec_.bins);
  }
}

double TrusteeModel::trust(const Vector& requirements) const {
  return trust_of(spec_, bounds(), requirements);
}

void TrusteeModel::refresh() const {
  if (!fit_pending_) return;
  fit_pending_ = false;
  FitResult fit = fit_bounds(*bins_, initial_);
  bounds_ = std::move(fit.bounds);
  loss_ = fit.loss;
}

void TrusteeModel::observe(const Vector& requirements, bool success) {
  observe(requirements, success, 1.0);
}

void TrusteeModel::observe(const Vector& requirements, bool success, double weight) {
  ++observations_;
  switch (spec_.update) {
    case UpdateRule::None:
      return;
    case UpdateRule::Natural:
      if (weight >= 0.5) natural_update(bounds_, requirements, success);
      return;
    case UpdateRule::Fit:
      bins_->add(requirements, success, weight);
      fit_pending_ = true;  // fitted when next read (refresh)
      return;
    case UpdateRule::Adam: {
      bins_->add(requirements, success, weight);
      FitResult fit = adam_fit(*bins_, spec_.adam, &bounds_);
      bounds_ = std::move(fit.bounds);
      loss_ = fit.loss;
      return;
    }
  }
}

}  // namespace trustalloc
