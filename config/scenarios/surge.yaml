# A shift with a surge (docs/capacity.md): two calm hours, a two-hour surge, a 15-minute break,
# then normal load; the belief about the person is learned online from scratch. During the surge
# the person tires and fails more, near the capability boundary and by lapses: a learner fed the
# raw outcomes comes to believe the person less capable than they are; the capacity methods'
# learner records each outcome at the rested-equivalent requirement and weighs each failure by
# the chance it was not a lapse. `belief_offset` (at the end of the surge, minute 240) against
# `belief_offset_raw` (a raw learner fed the same outcomes) is the diagnostic.
name: surge
description: "calm, a 2-hour surge, a break, normal load; the person learned online"
dimensions: 2
runs: 30
seed: 1
tasks:
  count: 2000                   # an upper bound; the shift's arrivals decide
  distribution: half_normal
  sigma: [0.40, 0.495]
outcome:
  model: logistic
  eta: 0.02
reward:
  success: {weights: [0.5, 0.5]}
  failure: {weights: [0, 0]}
allocation:
  tolerance: 0
kinds:
  human:
    cost: {weights: [0.3333333333333333, 0.3333333333333333]}
  robot:
    cost: {weights: [0.125, 0.125]}
agents:
  - id: human
    kind: human
    capabilities: [0.55, 0.75]
    belief: {lower: [0, 0], upper: [1, 1]}
    trust: {form: step, update: fit, bins: 25}
  - id: robot
    kind: robot
    capabilities: [0.70, 0.40]
    belief: {lower: [0.69, 0.39], upper: [0.71, 0.41]}
time:
  phases:
    - {minutes: 120, mean_gap: 0.8}    # calm
    - {minutes: 120, mean_gap: 0.25}   # the surge
    - {minutes: 15}                    # a break: no tasks
    - {minutes: 225, mean_gap: 0.4}    # normal load
  max_wait: 5
  durations:
    human: {base: 0.4, slope: 1.2}
    robot: {base: 0.2, slope: 0.6}
  belief_offset_at: 240
