/* Plays a cobra stream frame by frame through the C ABI, printing each frame's decode time.
 *   play_stream FILE.cobra [--preview K]      (K basis vectors only: a cheaper, coarser preview) */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <cobra/cobra.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s FILE.cobra [--preview K]\n", argv[0]);
    return 2;
  }
  uint32_t preview = argc >= 4 && strcmp(argv[2], "--preview") == 0 ? (uint32_t)atoi(argv[3]) : 0;
  cobra_decoder* decoder = NULL;
  if (cobra_decoder_open_file(argv[1], &decoder) != COBRA_OK) {
    fprintf(stderr, "play_stream: %s\n", cobra_last_error());
    return 1;
  }
  cobra_stream_info info;
  cobra_decoder_info(decoder, &info);
  printf("cobra %s: %u frames, %u vertices, %u triangles, %u basis vectors\n", cobra_version_string(), info.frames,
         info.vertices, info.triangles, info.bases);
  float* positions = malloc(sizeof(float) * 3 * info.vertices);
  double total = 0;
  for (uint32_t f = 0; f < info.frames; ++f) {
    double start = now_ms();
    if (cobra_decoder_frame(decoder, f, preview, positions, 3 * (size_t)info.vertices) != COBRA_OK) {
      fprintf(stderr, "play_stream: frame %u: %s\n", f, cobra_last_error());
      return 1;
    }
    double ms = now_ms() - start;
    total += ms;
    printf("frame %u: %.3f ms, vertex 0 at (%.4f %.4f %.4f)\n", f, ms, positions[0], positions[1], positions[2]);
  }
  printf("%u frames in %.2f ms, %.3f ms per frame\n", info.frames, total, total / info.frames);
  /* A bad call reports a status and a message instead of crashing. */
  if (cobra_decoder_frame(decoder, info.frames, 0, positions, 3 * (size_t)info.vertices) != COBRA_ERROR_INVALID_ARGUMENT)
    return 1;
  free(positions);
  cobra_decoder_close(decoder);
  return 0;
}
