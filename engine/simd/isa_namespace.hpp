#pragma once
// Every inline function and template that a file compiled for one instruction set defines
// lives in a namespace named after that set (tessera::simd::isa_avx512, ...), made inline so
// that code names it as plain tessera::simd / tessera::shaders.
//
// Why: a shader is compiled once per instruction set (shaders_cpp/CMakeLists.txt). An inline
// function is emitted as a weak copy by every object that uses it, and the linker keeps one.
// Were the AVX-512 object's copy of, say, vec3<float>::operator+ the one it kept, a CPU without
// AVX-512 would fault in the scalar shader. In its own namespace the AVX-512 copy is a
// different symbol, so that can never happen. (Inline functions of glm and the standard
// library cannot be renamed; the base objects come first on every link line, and the linker
// keeps the first copy: see shaders_cpp/CMakeLists.txt.)
//
// TESSERA_ISA is set per object by the build: base (SSE2 on x86-64; also the scalar
// instantiation), avx2, avx512.
#ifndef TESSERA_ISA
#define TESSERA_ISA base
#define TESSERA_ISA_IS_BASE 1
#else
#define TESSERA_ISA_IS_BASE 0
#endif
#define TESSERA_ISA_CAT2(a, b) a##b
#define TESSERA_ISA_CAT(a, b) TESSERA_ISA_CAT2(a, b)
#define TESSERA_ISA_NAMESPACE TESSERA_ISA_CAT(isa_, TESSERA_ISA)
