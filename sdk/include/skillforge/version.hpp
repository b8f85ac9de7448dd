// The SDK's version and the binary-compatibility facts a plugin is checked against.
#pragma once

// Semantic version of the SDK (docs/sdk.md says what each part promises).
#define SKILLFORGE_SDK_VERSION_MAJOR 0
#define SKILLFORGE_SDK_VERSION_MINOR 8
#define SKILLFORGE_SDK_VERSION_PATCH 0
#define SKILLFORGE_SDK_VERSION_STRING "0.8.0"

// The ABI version changes whenever an interface's layout (a virtual function, a value type's
// members) changes. The kernel refuses a plugin built against any other ABI version. It is part
// of an exported symbol's name, so the check reads the symbol table without running plugin code.
#define SKILLFORGE_ABI_VERSION 8

// Plugins and kernel exchange C++ objects (std::string, std::vector, exceptions), so they must
// share the C++ standard library and its ABI. This tag names both; a mismatch is refused.
#if defined(_LIBCPP_VERSION)
#define SKILLFORGE_STDLIB_TAG "libc++"
#elif defined(__GLIBCXX__)
#if defined(_GLIBCXX_USE_CXX11_ABI) && _GLIBCXX_USE_CXX11_ABI
#define SKILLFORGE_STDLIB_TAG "libstdc++-cxx11abi"
#else
#define SKILLFORGE_STDLIB_TAG "libstdc++-oldabi"
#endif
#else
#define SKILLFORGE_STDLIB_TAG "unknown-stdlib"
#endif

#if defined(__x86_64__)
#define SKILLFORGE_ARCH_TAG "x86_64"
#elif defined(__aarch64__)
#define SKILLFORGE_ARCH_TAG "aarch64"
#else
#define SKILLFORGE_ARCH_TAG "other-arch"
#endif

#define SKILLFORGE_COMPILER_TAG SKILLFORGE_ARCH_TAG "/" SKILLFORGE_STDLIB_TAG

// Exported symbols and classes whose type identity crosses the plugin boundary (exceptions
// caught by type in the kernel) keep default visibility even in plugins built with hidden.
#define SKILLFORGE_EXPORT __attribute__((visibility("default")))

#define SKILLFORGE_STRINGIFY_IMPL(x) #x
#define SKILLFORGE_STRINGIFY(x) SKILLFORGE_STRINGIFY_IMPL(x)
#define SKILLFORGE_CONCAT_IMPL(a, b) a##b
#define SKILLFORGE_CONCAT(a, b) SKILLFORGE_CONCAT_IMPL(a, b)
