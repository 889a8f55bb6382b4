name: twenty-agents
description: >
  Twenty parties in two camps: twelve prefer r0, eight prefer r1. The fallback's candidate, the
  conflict outcome, is r0 (mean E 0.68 against 0.64); r1 would leave the twelve below their
  conflict utility, so the whole r1 camp concedes at once and all agree in round 2.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.5, deadline: 5.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: r0, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r1, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r2, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r3, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r4, kind: human, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r5, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r6, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r7, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r8, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r9, kind: human, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r10, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r11, kind: robot, utilities: {r0: 0.8, r1: 0.6, '*': 0.1}}
  - {id: r12, kind: robot, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r13, kind: robot, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r14, kind: human, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r15, kind: robot, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r16, kind: robot, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r17, kind: robot, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r18, kind: robot, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
  - {id: r19, kind: human, utilities: {r0: 0.5, r1: 0.7, '*': 0.1}}
expect:
  assignee: r0
  agreed: true
  rounds: 2
