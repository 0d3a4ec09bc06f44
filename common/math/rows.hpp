// Matrices written the way the course writes them: row by row.
//
// GLM stores matrices column-major (m[column][row]); the slides print them
// row by row. These helpers let every matrix in common/math be typed exactly in
// the slide's layout, so that a reader can hold the code next to the slide.
#pragma once

#include <glm/glm.hpp>

namespace ms::math {

// Builds a 4x4 matrix from its rows, as printed on the slides.
inline glm::mat4 mat4FromRows(float r00, float r01, float r02, float r03,  //
                              float r10, float r11, float r12, float r13,  //
                              float r20, float r21, float r22, float r23,  //
                              float r30, float r31, float r32, float r33) {
    return glm::mat4(r00, r10, r20, r30,   // column 0
                     r01, r11, r21, r31,   // column 1
                     r02, r12, r22, r32,   // column 2
                     r03, r13, r23, r33);  // column 3
}

// Builds a 3x3 matrix from its rows.
inline glm::mat3 mat3FromRows(float r00, float r01, float r02,  //
                              float r10, float r11, float r12,  //
                              float r20, float r21, float r22) {
    return glm::mat3(r00, r10, r20, r01, r11, r21, r02, r12, r22);
}

// Entry (row, column) of a matrix, in the slide's reading order (0-based).
inline float at(const glm::mat4& m, int row, int col) { return m[col][row]; }
inline float at(const glm::mat3& m, int row, int col) { return m[col][row]; }

}  // namespace ms::math
