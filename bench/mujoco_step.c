// The yardstick of the MuJoCo engine's step (benches/mujoco.rs): the same mj_step calls made
// directly from C on the same compiled model, with the same torque written into qfrc_applied
// before each step. Built and run by bench/mujoco.sh against the mujoco-core wheel's headers and
// library (nothing here is committed as a binary).
//
//   mujoco_step MODEL.mjb STEPS REPEATS DOF...   prints {"ns_per_step": best over the repeats}

#include <mujoco/mujoco.h>

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc < 5) {
    fprintf(stderr, "usage: %s MODEL.mjb STEPS REPEATS DOF...\n", argv[0]);
    return 2;
  }
  mjModel* m = mj_loadModel(argv[1], NULL);
  if (!m) {
    fprintf(stderr, "cannot load %s\n", argv[1]);
    return 1;
  }
  long steps = atol(argv[2]);
  int repeats = atoi(argv[3]);
  int n = argc - 4;
  int* dofs = malloc(sizeof(int) * n);
  for (int i = 0; i < n; i++) dofs[i] = atoi(argv[4 + i]);
  mjData* d = mj_makeData(m);
  double best = 1e300;
  for (int r = 0; r < repeats; r++) {
    mj_resetData(m, d);
    mj_forward(m, d);
    double start = now();
    for (long k = 0; k < steps; k++) {
      // The torque pattern of the Rust side: a slow sine per joint.
      double t = 1e-3 * (double)(k % 1000);
      for (int i = 0; i < n; i++) d->qfrc_applied[dofs[i]] = 0.5 * (t - 0.5) * (i + 1);
      mj_step(m, d);
    }
    double per = (now() - start) / steps * 1e9;
    if (per < best) best = per;
  }
  printf("{\"ns_per_step\": %.1f, \"steps\": %ld, \"repeats\": %d, \"time\": %.6f}\n", best, steps, repeats, d->time);
  mj_deleteData(d);
  mj_deleteModel(m);
  free(dofs);
  return 0;
}
