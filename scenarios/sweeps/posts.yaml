# The issue's 2 x 20 sweep: small_post and cable_frame, 20 seeds each, with the planner as each
# scenario has it. `defvol sweep run scenarios/sweeps/posts.yaml --out out/posts --jobs 2` runs it
# here; `defvol sweep slurm ... --out /shared/posts` on a cluster (docs/sweeps.md).
name: posts
scenarios:
  - ../small_post.yaml
  - ../cable_frame.yaml
seeds: {first: 1, count: 20}
time_limit: 60
