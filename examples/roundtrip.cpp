// Encodes a PC2 + OBJ with the C++ API, decodes it again and prints rate and error.
//   roundtrip ANIM.pc2 MESH.obj [KG]
#include <cobra/cobra.hpp>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s ANIM.pc2 MESH.obj [KG]\n", argv[0]);
    return 2;
  }
  try {
    cobra::Animation animation = cobra::read_animation(argv[1], argv[2]);
    cobra::EncodeOptions options;
    if (argc > 3) options.target_kg = std::atof(argv[3]);
    cobra::EncodeReport report;
    std::vector<uint8_t> stream = cobra::encode(animation, options, &report);
    cobra::Decoder decoder(stream);
    cobra::Animation decoded = decoder.decode_all();
    std::printf("%u frames x %u vertices: %zu bytes, %.3f bpfv, KG %.4f (encoder said %.4f), N_B %u\n",
                animation.frames, animation.vertices, stream.size(), report.bpfv,
                cobra::kg_error(animation, decoded), report.kg_error, decoder.bases());
    return cobra::kg_error(animation, decoded) == report.kg_error ? 0 : 1;
  } catch (const cobra::Error& e) {
    std::fprintf(stderr, "roundtrip: %s: %s\n", cobra::error_code_name(e.code()), e.what());
    return 1;
  }
}
