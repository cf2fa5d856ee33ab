/* Replays event strings on a supervisor that des codegen --lang c generated, for
   codegen_test.cpp. Each line of the file argv[1] is a string of event ids separated by
   blanks; its output line has '1' (accepted) or '0' (rejected) per event, then 'm' when
   the state reached is marked and '-' otherwise. A step that disagrees with is_enabled
   prints '!'. Compiled with -DSUPERVISOR=PREFIX -DSUPERVISOR_HEADER="PREFIX.h". */
#include <stdio.h>

#include SUPERVISOR_HEADER

#define PASTE_(a, b) a##b
#define PASTE(a, b) PASTE_(a, b)
#define API(name) PASTE(SUPERVISOR, name)

int main(int argc, char** argv) {
  FILE* in;
  API(_state) state;
  unsigned long id = 0;
  int in_number = 0;
  int c;
  if (argc != 2 || (in = fopen(argv[1], "r")) == NULL) return 2;
  API(_init)(&state);
  while ((c = getc(in)) != EOF) {
    if (c >= '0' && c <= '9') {
      id = id * 10u + (unsigned long)(c - '0');
      in_number = 1;
      continue;
    }
    if (in_number) {
      const API(_event) event = (API(_event))id;
      const bool enabled = API(_is_enabled)(&state, event);
      const bool taken = API(_step)(&state, event);
      putchar(enabled != taken ? '!' : taken ? '1' : '0');
      id = 0;
      in_number = 0;
    }
    if (c == '\n') {
      putchar(API(_is_marked)(&state) ? 'm' : '-');
      putchar('\n');
      API(_init)(&state);
    }
  }
  fclose(in);
  return 0;
}
