// build_ppe_rows, fast path: the block part of the matrix (columns owned by this rank) is
// symmetric, so the block part of row c lists, in increasing order, exactly the rows r whose
// neighbour lists hold c. Two passes over the neighbour lists: (1) per row the diagonal, the
// entry counts and the few off-block entries (sorted per row); (2) every row r scatters its
// entries (c, r) into row c, rows in increasing order, so each row's block part comes out
// ordered. The input is verified to be symmetric on the way: the entries row c receives must
// fill its block part exactly, and two checksums of their values must match the ones of
// row c's own list; otherwise the caller falls back to sorting.
//
// The output is PETSc's two blocks (ppe_rows.hpp, PpeBlocks), written in place of the blocks
// of the matrix before when the pattern is the same: every offset and column is compared with
// the reference before it is overwritten, so the comparison costs no second copy of the
// pattern, and while it holds no array is reallocated and no off-diagonal column (which PETSc
// keeps compacted) is touched.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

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

/// Pass 1: counts, offsets (rows and blocks), diagonals, off-block entries and the checksums
/// of every row's own block entries; `ref` becomes null at the first difference from it.
/// "" or an error message.
template <class Index>
std::string count_rows(const RowScan& scan, const Columns& columns, PpeRows& rows,
                       PpeRowsScratch& s, PpeBlocks<Index>& out, const PpePattern<Index>*& ref)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    const std::int32_t below = columns.below;
    const auto n_local = static_cast<std::uint32_t>(n);
    if (ref && (ref->n_rows != rows.n_rows || ref->first_row != rows.first_row ||
                ref->n_global != rows.n_global))
        ref = nullptr; // before the resize: an aliased reference has n + 1 offsets
    rows.offset.resize(n + 1);
    rows.n_diagonal.resize(n);
    rows.n_off_diagonal.resize(n);
    out.diag_offset.resize(n + 1);
    out.off_offset.resize(n + 1);
    s.diagonal.resize(n);
    s.checksum.resize(2 * n);
    s.n_below.resize(n);
    s.off_offset.resize(n + 1);
    s.off_column.clear();
    s.off_value.clear();
    rows.offset[0] = 0;
    s.off_offset[0] = 0;
    out.diag_offset[0] = out.off_offset[0] = 0;
    std::int64_t n_diag = 0;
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
        n_diag += rows.n_diagonal[r];
        if (n_diag > std::numeric_limits<Index>::max() ||
            static_cast<std::int64_t>(off_end) > std::numeric_limits<Index>::max())
            return "more than " + std::to_string(std::numeric_limits<Index>::max()) +
                   " matrix entries on this rank exceed PETSc's index range (build PETSc with "
                   "64-bit indices)";
        const auto d_next = static_cast<Index>(n_diag);
        const auto o_next = static_cast<Index>(off_end);
        if (ref && (ref->diag_offset[r + 1] != d_next || ref->off_offset[r + 1] != o_next))
            ref = nullptr; // compared before the (possibly aliased) entry is overwritten
        out.diag_offset[r + 1] = d_next;
        out.off_offset[r + 1] = o_next;
    }
    return "";
}

/// Pass 2: the diagonal block by transposition (local columns); false if the input is not
/// symmetric. `ref` becomes null at the first column that differs from it.
template <class Index>
bool scatter_block(const RowScan& scan, const Columns& columns, PpeRows& rows,
                   PpeRowsScratch& s, PpeBlocks<Index>& out, const PpePattern<Index>*& ref)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    const std::int32_t below = columns.below;
    const std::int32_t block_end = below + static_cast<std::int32_t>(n);
    s.cursor.resize(2 * n); // [start of the row's block part, its end)
    for (std::size_t r = 0; r < n; ++r) {
        s.cursor[2 * r] = static_cast<std::int64_t>(out.diag_offset[r]);
        s.cursor[2 * r + 1] = static_cast<std::int64_t>(out.diag_offset[r + 1]);
    }
    std::int64_t* __restrict cursor = s.cursor.data();
    Index* __restrict out_column = out.diag_column.data();
    Real* __restrict out_value = out.diag_value.data();
    const Index* ref_column = ref ? ref->diag_column : nullptr; // may alias out_column
    const std::int32_t* __restrict code = scan.code;
    const LocalIndex* __restrict index = scan.list.index.data();
    const Real* __restrict w_lap = scan.list.w_lap.data();
    const Real c = scan.c;
    for (std::size_t r = 0; r < n; ++r) {
        const auto local_r = static_cast<Index>(r);
        if (cursor[2 * r] == cursor[2 * r + 1]) return false; // rows before r overfilled it
        const std::int64_t diag = cursor[2 * r]++;
        if (ref_column && ref_column[diag] != local_r) ref_column = nullptr;
        out_column[diag] = local_r;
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
            if (ref_column && ref_column[pos] != local_r) ref_column = nullptr;
            out_column[pos] = local_r;
            out_value[pos] = -c * w;
        }
    }
    for (std::size_t r = 0; r < n; ++r)
        if (cursor[2 * r] != cursor[2 * r + 1]) return false; // fewer than row's own
    if (!ref_column) ref = nullptr;
    return true;
}

/// The block part received: increasing columns, and the values of each row's own list.
template <class Index>
bool block_matches_lists(const PpeRows& rows, const PpeRowsScratch& s,
                         const PpeBlocks<Index>& out)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    for (std::size_t r = 0; r < n; ++r) {
        const auto block = static_cast<std::size_t>(out.diag_offset[r]);
        const auto block_end = static_cast<std::size_t>(out.diag_offset[r + 1]);
        Real sum = 0, tagged = 0;
        for (std::size_t e = block; e < block_end; ++e) {
            if (e > block && out.diag_column[e] <= out.diag_column[e - 1]) return false; // twice
            const auto k = static_cast<std::size_t>(out.diag_column[e]);
            if (k == r) continue; // the diagonal
            sum += out.diag_value[e];
            tagged += out.diag_value[e] * tag(k);
        }
        const Real tolerance =
            1e-12 * (std::abs(s.diagonal[r]) + std::abs(s.checksum[2 * r]) +
                     std::abs(s.checksum[2 * r + 1]));
        if (!(std::abs(sum - s.checksum[2 * r]) <= tolerance) ||
            !(std::abs(tagged - s.checksum[2 * r + 1]) <= tolerance))
            return false; // weights not symmetric
    }
    return true;
}

/// The off-diagonal block from pass 1's sorted entries. Its columns are compared with `ref`
/// first; they are written unless they equal the reference's own (aliased, compacted) ones.
template <class Index>
void write_off_block(const PpeRowsScratch& s, PpeBlocks<Index>& out,
                     const PpePattern<Index>*& ref)
{
    const std::size_t n_off = s.off_column.size();
    for (std::size_t e = 0; ref && e < n_off; ++e)
        if (static_cast<std::int64_t>(ref->off_global[ref->off_column[e]]) != s.off_column[e])
            ref = nullptr;
    // At least one element, so that data() is never null for PETSc.
    const bool aliased = ref && ref->off_column == out.off_column.data();
    resize_for_overwrite(out.off_column, std::max<std::size_t>(n_off, 1));
    resize_for_overwrite(out.off_value, std::max<std::size_t>(n_off, 1));
    for (std::size_t e = 0; e < n_off; ++e) {
        if (!aliased) out.off_column[e] = static_cast<Index>(s.off_column[e]);
        out.off_value[e] = s.off_value[e];
    }
}

} // namespace

template <class Index>
bool build_blocks_symmetric(const RowScan& scan, const Columns& columns, PpeRows& rows,
                            PpeRowsScratch& s, PpeBlocks<Index>& out,
                            const PpePattern<Index>* ref, bool& same, std::string& error)
{
    same = false;
    error = count_rows(scan, columns, rows, s, out, ref);
    if (!error.empty()) return true;
    const auto n = static_cast<std::size_t>(rows.n_rows);
    const auto n_diag = static_cast<std::size_t>(out.diag_offset[n]);
    // With the reference's pattern so far the sizes are the reference's: no reallocation.
    resize_for_overwrite(out.diag_column, std::max<std::size_t>(n_diag, 1));
    resize_for_overwrite(out.diag_value, std::max<std::size_t>(n_diag, 1));
    if (!scatter_block(scan, columns, rows, s, out, ref)) return false;
    if (!block_matches_lists(rows, s, out)) return false;
    write_off_block(s, out, ref);
    same = ref != nullptr;
    return true;
}

template bool build_blocks_symmetric<std::int32_t>(const RowScan&, const Columns&, PpeRows&,
                                                   PpeRowsScratch&, PpeBlocks<std::int32_t>&,
                                                   const PpePattern<std::int32_t>*, bool&,
                                                   std::string&);
template bool build_blocks_symmetric<std::int64_t>(const RowScan&, const Columns&, PpeRows&,
                                                   PpeRowsScratch&, PpeBlocks<std::int64_t>&,
                                                   const PpePattern<std::int64_t>*, bool&,
                                                   std::string&);

} // namespace mpsflow::ppe_rows_detail
