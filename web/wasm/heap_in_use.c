/* Bytes the WebAssembly decoder's allocator holds for live allocations: what a leak would grow (the heap itself only
 * ever grows, so its size alone would hide a leak that fits in memory already reserved). */
#include <malloc.h>

__attribute__((used)) unsigned cobra_wasm_heap_in_use(void) { return (unsigned)mallinfo().uordblks; }
