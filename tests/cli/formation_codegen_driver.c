/* Calls the formation_step that des codegen --formation generated, for
   formation_codegen_test.cpp. Each line of the file argv[1] is "t x y" (hex floats, as
   %a writes them), or "init" to start again with formation_init; the output line per
   call is "status region label rotating ux uy", the last two as %a, so that no digit is
   lost. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "formation.h"

int main(int argc, char** argv) {
  FILE* in;
  formation_state state;
  char line[256];
  if (argc != 2 || (in = fopen(argv[1], "r")) == NULL) return 2;
  formation_init(&state);
  while (fgets(line, sizeof line, in) != NULL) {
    char* at = line;
    double t, x, y, ux, uy;
    formation_status status;
    if (strncmp(line, "init", 4) == 0) {
      formation_init(&state);
      continue;
    }
    t = strtod(at, &at);
    x = strtod(at, &at);
    y = strtod(at, &at);
    status = formation_step(&state, t, x, y, &ux, &uy);
    printf("%d %lu %d %d %a %a\n", (int)status, (unsigned long)state.region, (int)state.label,
           formation_rotating(&state, t) ? 1 : 0, ux, uy);
  }
  fclose(in);
  return 0;
}
