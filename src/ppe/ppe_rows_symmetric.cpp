// build_ppe_rows, fast path: the block part of the matrix (columns owned by this rank) is
// symmetric, so the block part of row c lists, in increasing order, exactly the rows r whose
// neighbour lists hold c. Two passes over the neighbour lists: (1) per row the diagonal, the
// entry counts and the few off-block entries (sorted per row); (2) every row r scatters its
// entries (c, r) into row c, rows in increasing order, so each row's block part comes out
// ordered. The input is verified to be symmetric on the way: the entries row c receives must
// fill its block part exactly, and two checksums of their values must match the ones of
// row c's own list; otherwise the caller falls back to sorting.
#include <cmath>
#include <cstddef>

#include "mpsflow/core/vector_growth.hpp"
#include "ppe_rows_detail.hpp"

namespace mpsflow::ppe_rows_detail {

namespace {

/// Weight of the second checksum, varying with the other index of an entry.
inline Real tag(std::size_t k) { return 1.0 + 0.125 * static_cast<Real>(k & 7u); }

/// Insertion sort of the (few) off-block entries [begin, end) of one row by column.
void sort_off_block(std::vector<std::int64_t>& column, std::vector<Real>& value,
                    std::size_t begin, std::size_t end)
{
    for (std::size_t a = begin + 1; a < end; ++a) {
        const std::int64_t c = column[a];
        const Real v = value[a];
        std::size_t b = a;
        for (; b > begin && column[b - 1] > c; --b) {
            column[b] = column[b - 1];
            value[b] = value[b - 1];
        }
        column[b] = c;
        value[b] = v;
    }
}

/// Pass 1: counts, offsets, diagonals, off-block entries and the checksums of every row's own
/// block entries. "" or an error message.
std::string count_rows(const RowScan& scan, const Columns& columns, PpeRows& rows,
                       PpeRowsScratch& s)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    const std::int32_t below = columns.below;
    const auto n_local = static_cast<std::uint32_t>(n);
    rows.offset.resize(n + 1);
    rows.n_diagonal.resize(n);
    rows.n_off_diagonal.resize(n);
    s.diagonal.resize(n);
    s.checksum.resize(2 * n);
    s.n_below.resize(n);
    s.off_offset.resize(n + 1);
    s.off_column.clear();
    s.off_value.clear();
    rows.offset[0] = 0;
    s.off_offset[0] = 0;
    for (std::size_t r = 0; r < n; ++r) {
        const std::int32_t own = below + static_cast<std::int32_t>(r);
        std::int32_t n_block = 0;
        Real sum = 0, tagged = 0;
        const std::string error =
            scan_row(scan, rows, r, own, s.diagonal[r], [&](std::int32_t cj, Real v) {
                const auto local = static_cast<std::uint32_t>(cj - below);
                if (local < n_local) {
                    ++n_block;
                    sum += v;
                    tagged += v * tag(local);
                } else {
                    s.off_column.push_back(
                        columns.global(static_cast<std::size_t>(cj), rows, s.ghost_columns));
                    s.off_value.push_back(v);
                }
            });
        if (!error.empty()) return error;
        const std::size_t off_begin = static_cast<std::size_t>(s.off_offset[r]);
        const std::size_t off_end = s.off_column.size();
        sort_off_block(s.off_column, s.off_value, off_begin, off_end);
        std::int32_t n_below = 0;
        while (off_begin + static_cast<std::size_t>(n_below) < off_end &&
               s.off_column[off_begin + static_cast<std::size_t>(n_below)] < rows.first_row)
            ++n_below;
        s.off_offset[r + 1] = static_cast<std::int64_t>(off_end);
        s.n_below[r] = n_below;
        rows.n_diagonal[r] = n_block + 1;
        rows.n_off_diagonal[r] = static_cast<std::int32_t>(off_end - off_begin);
        rows.offset[r + 1] = rows.offset[r] + rows.n_diagonal[r] + rows.n_off_diagonal[r];
        s.checksum[2 * r] = sum;
        s.checksum[2 * r + 1] = tagged;
    }
    return "";
}

/// Pass 2: the block parts by transposition; false if the input is not symmetric.
bool scatter_block(const RowScan& scan, const Columns& columns, PpeRows& rows,
                   PpeRowsScratch& s)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    const std::int32_t below = columns.below;
    const std::int32_t block_end = below + static_cast<std::int32_t>(n);
    s.cursor.resize(2 * n); // [start of the block part, its end) per row
    for (std::size_t r = 0; r < n; ++r) {
        s.cursor[2 * r] = rows.offset[r] + s.n_below[r];
        s.cursor[2 * r + 1] = s.cursor[2 * r] + rows.n_diagonal[r];
    }
    std::int64_t* __restrict cursor = s.cursor.data();
    std::int64_t* __restrict out_column = rows.column.data();
    Real* __restrict out_value = rows.value.data();
    const std::int32_t* __restrict code = scan.code;
    const LocalIndex* __restrict index = scan.list.index.data();
    const Real* __restrict w_lap = scan.list.w_lap.data();
    const Real c = scan.c;
    for (std::size_t r = 0; r < n; ++r) {
        const std::int64_t global_r = rows.first_row + static_cast<std::int64_t>(r);
        if (cursor[2 * r] == cursor[2 * r + 1]) return false; // rows before r overfilled it
        const std::int64_t diag = cursor[2 * r]++;
        out_column[diag] = global_r;
        out_value[diag] = s.diagonal[r];
        if (rows.role[r] == kDirichlet) continue; // diagonal-only row (particles layout)
        const auto i = static_cast<std::size_t>(rows.owner[r]);
        const std::int32_t own = below + static_cast<std::int32_t>(r);
        const auto end = static_cast<std::size_t>(scan.list.offset[i + 1]);
        for (auto p = static_cast<std::size_t>(scan.list.offset[i]); p < end; ++p) {
            const std::int32_t cj = code[index[p]];
            const Real w = w_lap[p];
            if (cj < below || cj >= block_end || cj == own || w == 0) continue;
            const auto row = static_cast<std::size_t>(cj - below);
            if (cursor[2 * row] == cursor[2 * row + 1]) return false; // more than row's own
            const std::int64_t pos = cursor[2 * row]++;
            out_column[pos] = global_r;
            out_value[pos] = -c * w;
        }
    }
    for (std::size_t r = 0; r < n; ++r)
        if (cursor[2 * r] != cursor[2 * r + 1]) return false; // fewer than row's own
    return true;
}

} // namespace

bool build_rows_symmetric(const RowScan& scan, const Columns& columns, PpeRows& rows,
                          PpeRowsScratch& s, std::string& error)
{
    error = count_rows(scan, columns, rows, s);
    if (!error.empty()) return true;
    const auto n = static_cast<std::size_t>(rows.n_rows);
    const auto n_entries = static_cast<std::size_t>(rows.offset[n]);
    resize_for_overwrite(rows.column, n_entries);
    resize_for_overwrite(rows.value, n_entries);
    if (!scatter_block(scan, columns, rows, s)) return false;
    for (std::size_t r = 0; r < n; ++r) {
        // The block part received: increasing columns, and the values of the row's own list.
        auto out = static_cast<std::size_t>(rows.offset[r]);
        const auto block = out + static_cast<std::size_t>(s.n_below[r]);
        const auto block_end = block + static_cast<std::size_t>(rows.n_diagonal[r]);
        Real sum = 0, tagged = 0;
        for (std::size_t e = block; e < block_end; ++e) {
            if (e > block && rows.column[e] <= rows.column[e - 1]) return false; // listed twice
            const auto k = static_cast<std::size_t>(rows.column[e] - rows.first_row);
            if (k == r) continue; // the diagonal
            sum += rows.value[e];
            tagged += rows.value[e] * tag(k);
        }
        const Real tolerance =
            1e-12 * (std::abs(s.diagonal[r]) + std::abs(s.checksum[2 * r]) +
                     std::abs(s.checksum[2 * r + 1]));
        if (!(std::abs(sum - s.checksum[2 * r]) <= tolerance) ||
            !(std::abs(tagged - s.checksum[2 * r + 1]) <= tolerance))
            return false; // weights not symmetric
        // The off-block entries around the block part.
        const auto off_begin = static_cast<std::size_t>(s.off_offset[r]);
        const auto off_end = static_cast<std::size_t>(s.off_offset[r + 1]);
        for (std::size_t e = off_begin; e < off_end; ++e) {
            if (e == off_begin + static_cast<std::size_t>(s.n_below[r]))
                out += static_cast<std::size_t>(rows.n_diagonal[r]); // skip the block part
            rows.column[out] = s.off_column[e];
            rows.value[out++] = s.off_value[e];
        }
    }
    return true;
}

} // namespace mpsflow::ppe_rows_detail
