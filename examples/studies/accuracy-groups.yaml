# The accuracy study's reference and default alone (examples/studies/accuracy.yaml): five seeds
# each of the paper's squeeze at a fixed t_c / 50 and at the default step. The check that a change
# of the solver keeps its answers where it changes the round-off: its groups against the same
# study run by the gsdem before the change, each difference against the reference's seed spread.
#   gsdem study examples/studies/accuracy-groups.yaml --jobs 2     # about 4 minutes; resumable
name: accuracy-groups
scene: ../squeeze-650.yaml
set: {output.every_s: 0.05}
sweep: {seed: [1, 2, 3, 4, 5]}
reference: reference
cases:
  - {name: reference, set: {time_step.adaptive: false, time_step.fraction_of_contact_time: 0.02}}
  - {name: default}                                           # adaptive, t_c / 10, symplectic Euler
