# Certificates to and from JSON, and the digests that bind them to their specs. Outside the kernel: the trusted
# checker (src/kernel) holds no parsing code, and what this module reads is only a candidate for it to check.
add_library(iinv_codec STATIC certificate_json.cpp certificate_digest.cpp)
target_include_directories(iinv_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_codec PUBLIC iinv_kernel nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto iinv_warnings)
