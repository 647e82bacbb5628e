/* Runs the golden vectors against the runtime built with the generated header, as a target
 * build would: the same file is compiled as C99 (-std=c99 -pedantic -Werror) and as C++
 * (golden_check.cc), each with vm_real double and float.
 *   golden_check GOLDEN_FILE
 * Tolerances, relative to each record's scale (golden_vectors.h): 4 ulp in double (the controller-export acceptance);
 * 256 ulp in float, i.e. 3.1e-5: the float map's exponent arguments C x carry up to 51 ulp and
 * the reference model's state accumulates a few ulp per period. Exit 0 when every record
 * matches, 1 otherwise (each mismatch printed). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "valve_params.h"

#ifdef VM_REAL_FLOAT
#define GOLDEN_ULPS 256.0
#else
#define GOLDEN_ULPS 4.0
#endif

static int Near(double got, double expected, double scale) {
  return fabs(got - expected) <= GOLDEN_ULPS * (double)VM_REAL_EPSILON * scale;
}

int main(int argc, char** argv) {
  FILE* file;
  char line[512];
  long records = 0, failures = 0, line_number = 0;
  vm_spool_controller_state state;
  memset(&state, 0, sizeof state);
  if (argc != 2 || (file = fopen(argv[1], "r")) == NULL) {
    fprintf(stderr, "usage: golden_check GOLDEN_FILE (readable)\n");
    return 2;
  }
  while (fgets(line, sizeof line, file) != NULL) {
    double a, b, c, d, e, f, g;
    int inside;
    ++line_number;
    if (line[0] == '#' || line[0] == '\n') continue;
    ++records;
    if (sscanf(line, "meter_out_flow %lf %lf %lf", &a, &b, &c) == 3) {
      vm_real q = -1;
      vm_flow_from_spool(&valve_metering.meter_out, (vm_real)a, (vm_real)b, &q);
      if (!Near(q, c, fabs(c))) {
        ++failures;
        printf("line %ld: meter-out flow(%.17g, %.17g) = %.17g, expected %.17g\n", line_number, a, b, (double)q, c);
      }
    } else if (sscanf(line, "meter_out_inverse %lf %lf %lf", &a, &b, &c) == 3) {
      vm_real x = -1;
      vm_spool_from_flow(&valve_metering.meter_out, (vm_real)a, (vm_real)b, &x, NULL);
      if (!Near(x, c, fabs(c))) {
        ++failures;
        printf("line %ld: meter-out inverse(%.17g, %.17g) = %.17g, expected %.17g\n", line_number, a, b, (double)x, c);
      }
    } else if (sscanf(line, "flow %lf %lf %lf", &a, &b, &c) == 3) {
      vm_real q = -1;
      vm_flow_from_spool(&valve_map, (vm_real)a, (vm_real)b, &q);
      if (!Near(q, c, fabs(c))) {
        ++failures;
        printf("line %ld: flow(%.17g, %.17g) = %.17g, expected %.17g\n", line_number, a, b, (double)q, c);
      }
    } else if (sscanf(line, "inverse %lf %lf %lf", &a, &b, &c) == 3) {
      vm_real x = -1;
      vm_spool_from_flow(&valve_map, (vm_real)a, (vm_real)b, &x, NULL);
      if (!Near(x, c, fabs(c))) {
        ++failures;
        printf("line %ld: inverse(%.17g, %.17g) = %.17g, expected %.17g\n", line_number, a, b, (double)x, c);
      }
    } else if (sscanf(line, "zone %lf %lf %d", &a, &b, &inside) == 3) {
#if VALVE_HAS_ZONE
      if (vm_in_zone(&valve_zone, (vm_real)a, (vm_real)b) != inside) {
        ++failures;
        printf("line %ld: in_zone(%.17g, %.17g) != %d\n", line_number, a, b, inside);
      }
#endif
    } else if (sscanf(line, "map_update %lf %lf %lf %lf %lf %lf %lf", &a, &b, &c, &d, &g, &e, &f) == 7) {
#if VALVE_HAS_MAP_UPDATE
      /* The settings as exported, and accepted by the runtime for both edges' maps. */
      static vm_map_update_state adaptation;
      const vm_map_update_config* u = &valve_map_update_config;
      if (!Near(u->forgetting, a, a) || !Near(u->bound, b, b) || !Near(u->covariance_initial, c, c) ||
          !Near(u->covariance_max, d, d) || !Near(u->common_drift, g, g) ||
          !Near(valve_steady_flow_gate.window_s, e, e) || !Near(valve_steady_flow_gate.tolerance, f, f) ||
          vm_map_update_init(&adaptation, &valve_metering.meter_in, u) != VM_OK ||
          vm_map_update_init(&adaptation, &valve_metering.meter_out, u) != VM_OK) {
        ++failures;
        printf("line %ld: map update settings differ from the header's or the runtime refuses them\n", line_number);
      }
#else
      ++failures;
      printf("line %ld: map update record but the header has no map update\n", line_number);
#endif
    } else if (strncmp(line, "spool reset", 11) == 0) {
      memset(&state, 0, sizeof state);
    } else if (sscanf(line, "spool %lf %lf %lf %lf %lf %lf", &a, &b, &c, &d, &e, &f) == 6) {
#if VALVE_HAS_SPOOL_CONTROLLER
      vm_real voltage = 0, reference = 0;
      vm_spool_controller_step(&valve_spool_controller, &state, (vm_real)a, (vm_real)b, &voltage, &reference);
      if (!Near(voltage, c, e) || !Near(reference, d, f)) {
        ++failures;
        printf("line %ld: spool step: %.17g V, x_ref %.17g m; expected %.17g V, %.17g m\n", line_number,
               (double)voltage, (double)reference, c, d);
      }
#endif
    } else {
      ++failures;
      printf("line %ld: unreadable record: %s", line_number, line);
    }
  }
  fclose(file);
  printf("%ld golden records, %ld mismatches (tolerance %.0f ulp of vm_real)\n", records, failures, GOLDEN_ULPS);
  return failures == 0 && records > 0 ? 0 : 1;
}
