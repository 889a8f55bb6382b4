// The peer methods' learners, each against its own description on small hand-computed cases, and
// the capability posterior of the exploring rules.
#include "trustalloc/core/peer_learners.hpp"

#include "trustalloc/core/capability_posterior.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>

namespace trustalloc {
namespace {

Vector point(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

double sigmoid(double z) {
  return 1.0 / (1.0 + std::exp(-z));
}

TEST(BetaReputation, IsTheMeanOfBetaOfSuccessesAndFailuresPlusOne) {
  BetaReputation b;
  EXPECT_DOUBLE_EQ(b.trust(), 0.5) << "Beta(1, 1): no evidence";
  for (bool s : {true, true, false, true}) b.observe(s);
  EXPECT_DOUBLE_EQ(b.trust(), 4.0 / 6.0);  // (3 + 1) / (3 + 1 + 2)
}

TEST(LogisticLearner, WithoutDataIsItsPriorN0TenI) {
  const LogisticLearner lr(2);
  EXPECT_DOUBLE_EQ(lr.trust(point({0.3, 0.9})), 0.5);
  EXPECT_TRUE(lr.covariance().isApprox(10.0 * Eigen::MatrixXd::Identity(3, 3)));
}

// One success at λ̄ = 0.5 (x = [1, 0.5]): the MAP is along x, ŵ = s·x/|x|², with
// s = v·(1 − σ(s))·|x|² = 12.5·(1 − σ(s)) (the stationary point of the log posterior); the
// covariance is (σ(s)(1 − σ(s))·x·xᵀ + I/10)⁻¹.
TEST(LogisticLearner, OneSuccessGivesTheHandComputedLaplacePosterior) {
  LogisticLearner lr(1);
  const Vector x = point({1.0, 0.5});
  lr.observe(point({0.5}), true);
  double s = 1.0;  // fixed point of s = 12.5(1 − σ(s)), by bisection
  for (double lo = 0, hi = 12.5, k = 0; k < 200; ++k) {
    s = 0.5 * (lo + hi);
    (s - 12.5 * (1.0 - sigmoid(s)) > 0 ? hi : lo) = s;
  }
  const Vector expected = s * x / x.squaredNorm();
  EXPECT_NEAR((lr.map() - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR(lr.gradient(lr.map()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(lr.trust(point({0.5})), sigmoid(s), 1e-9);
  const double q = sigmoid(s) * (1.0 - sigmoid(s));
  const Eigen::MatrixXd h = q * x * x.transpose() + 0.1 * Eigen::MatrixXd::Identity(2, 2);
  EXPECT_TRUE(lr.covariance().isApprox(h.inverse(), 1e-9));
}

TEST(LogisticLearner, ThompsonDrawsHaveThePosteriorsMeanAndCovariance) {
  LogisticLearner lr(2);
  Rng data(3);
  for (int k = 0; k < 40; ++k) {
    const Vector task = point({data.uniform(), data.uniform()});
    lr.observe(task, data.uniform() < 0.7);
  }
  Rng rng(11);
  const int draws = 40000;
  Vector mean = Vector::Zero(3);
  Eigen::MatrixXd second = Eigen::MatrixXd::Zero(3, 3);
  for (int k = 0; k < draws; ++k) {
    const Vector w = lr.sample(rng);
    mean += w / draws;
    second += w * w.transpose() / draws;
  }
  const Eigen::MatrixXd cov = second - mean * mean.transpose();
  const Eigen::MatrixXd expected = lr.covariance();
  EXPECT_LT((mean - lr.map()).lpNorm<Eigen::Infinity>(), 0.05 * std::sqrt(expected.maxCoeff()));
  EXPECT_LT((cov - expected).lpNorm<Eigen::Infinity>(), 0.05 * expected.maxCoeff());
}

// Data from a logistic truth: the learner finds the boundary (success below 0.6, failure above).
TEST(LogisticLearner, LearnsWhereSuccessTurnsToFailure) {
  LogisticLearner lr(1);
  Rng rng(5);
  for (int k = 0; k < 400; ++k) {
    const double level = rng.uniform();
    lr.observe(point({level}), rng.uniform() < sigmoid((0.6 - level) / 0.05));
  }
  EXPECT_GT(lr.trust(point({0.4})), 0.9);
  EXPECT_LT(lr.trust(point({0.8})), 0.1);
  EXPECT_NEAR(lr.trust(point({0.6})), 0.5, 0.15);
}

// Outcomes of an agent at (0.4, 0.7): the posterior's marginals close in on it.
TEST(CapabilityPosterior, ConcentratesOnTheCapabilityWithData) {
  const Bounds prior{Vector::Zero(2), Vector::Ones(2)};
  CapabilityPosterior p(prior, 25, 50, 0.02);
  const Vector truth = point({0.4, 0.7});
  Rng rng(1);
  const double sd0 = p.sd().maxCoeff();
  EXPECT_NEAR(sd0, std::sqrt(1.0 / 12.0), 0.01) << "uniform on [0, 1]";
  for (int k = 0; k < 300; ++k) {
    const Vector x = point({rng.uniform(), rng.uniform()});
    p.observe(x, rng.uniform() < p.likelihood(truth, x));
  }
  EXPECT_LT(p.sd().maxCoeff(), 0.1 * sd0);
  EXPECT_LT((p.mean() - truth).lpNorm<Eigen::Infinity>(), 0.05);
  EXPECT_GT(p.predictive(point({0.2, 0.5})), 0.9);
  EXPECT_LT(p.predictive(point({0.6, 0.5})), 0.1);
  Rng draws(2);
  for (int k = 0; k < 20; ++k) EXPECT_LT((p.sample(draws) - truth).lpNorm<Eigen::Infinity>(), 0.15);
}

// A trial is worth something while the belief is uncertain and the answer could change later
// choices; nothing once it is exact.
TEST(CapabilityPosterior, ATrialIsWorthNothingOnceTheBeliefIsExact) {
  const std::vector<Vector> future = {point({0.3, 0.3}), point({0.5, 0.6}), point({0.8, 0.2})};
  const std::vector<double> others(future.size(), 0.2);  // what the rest of the team earns
  auto reward = [](const Vector& x, double q) { return q * x.mean() - 0.1 * x.mean(); };
  const CapabilityPosterior uncertain(Bounds{Vector::Zero(2), Vector::Ones(2)}, 25, 50, 0.02);
  EXPECT_GT(value_of_trial(uncertain, point({0.5, 0.5}), future, others, reward), 0.0);
  const CapabilityPosterior exact(Bounds{point({0.6, 0.6}), point({0.6, 0.6})}, 25, 1, 0.02);
  ASSERT_TRUE(exact.exact());
  EXPECT_EQ(value_of_trial(exact, point({0.5, 0.5}), future, others, reward), 0.0);
}

}  // namespace
}  // namespace trustalloc
