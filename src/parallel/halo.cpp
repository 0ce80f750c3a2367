#include "mpsflow/parallel/halo.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>
#include <string>
#include <type_traits>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {

// Message tags, one per operation (every operation completes before returning, so these
// only guard against mixing up in-flight messages of different kinds).
constexpr int kTagMigrate = 7101;
constexpr int kTagGhost = 7102;
constexpr int kTagForward = 7103;
constexpr int kTagReverse = 7104;

static_assert(std::is_trivially_copyable_v<ParticleRecord>,
              "ParticleRecord travels as raw bytes");
static_assert(std::is_same_v<Real, double>, "Real is sent as MPI_DOUBLE");
static_assert(sizeof(VecD) == kDim * sizeof(Real), "VecD is sent as kDim MPI_DOUBLEs");

/// An MPI count must fit an int; a larger message is a per-rank overflow.
int checked_count(std::size_t n, const char* what)
{
    if (n > static_cast<std::size_t>(INT_MAX))
        fatal_one(std::string("halo: message too large in ") + what + " (" + std::to_string(n) +
                  " items)");
    return static_cast<int>(n);
}

/// One ParticleRecord as a committed contiguous MPI type (freed on scope exit).
class RecordType {
  public:
    RecordType()
    {
        MPI_Type_contiguous(static_cast<int>(sizeof(ParticleRecord)), MPI_BYTE, &type_);
        MPI_Type_commit(&type_);
    }
    ~RecordType() { MPI_Type_free(&type_); }
    RecordType(const RecordType&) = delete;
    RecordType& operator=(const RecordType&) = delete;
    MPI_Datatype get() const { return type_; }

  private:
    MPI_Datatype type_ = MPI_DATATYPE_NULL;
};

/// Sparse all-to-all of particle records. `send` holds the records grouped by destination
/// rank (ascending), `send_count[r]` of them for rank r. Returns the received records grouped
/// by source rank (ascending), each group in the sender's order; `recv_count[r]` is set.
std::vector<ParticleRecord> alltoall_records(MPI_Comm comm, int tag,
                                             const std::vector<ParticleRecord>& send,
                                             const std::vector<int>& send_count,
                                             std::vector<int>& recv_count)
{
    const int size = static_cast<int>(send_count.size());
    recv_count.assign(send_count.size(), 0);
    MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);

    std::size_t n_recv = 0;
    for (const int c : recv_count) n_recv += static_cast<std::size_t>(c);
    std::vector<ParticleRecord> recv(n_recv);

    const RecordType type;
    std::vector<MPI_Request> requests;
    std::size_t offset = 0;
    for (int r = 0; r < size; ++r) {
        const int c = recv_count[static_cast<std::size_t>(r)];
        if (c == 0) continue;
        requests.emplace_back();
        MPI_Irecv(recv.data() + offset, c, type.get(), r, tag, comm, &requests.back());
        offset += static_cast<std::size_t>(c);
    }
    offset = 0;
    for (int r = 0; r < size; ++r) {
        const int c = send_count[static_cast<std::size_t>(r)];
        if (c == 0) continue;
        requests.emplace_back();
        // MPI-3 takes a const buffer; the cast keeps older headers happy.
        MPI_Isend(const_cast<ParticleRecord*>(send.data() + offset), c, type.get(), r, tag, comm,
                  &requests.back());
        offset += static_cast<std::size_t>(c);
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    return recv;
}

/// Records of the owned particles in `lists` (per rank), flattened in rank order.
std::vector<ParticleRecord> pack_records(const Particles& particles,
                                         const std::vector<std::vector<LocalIndex>>& lists,
                                         std::vector<int>& count)
{
    count.assign(lists.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < lists.size(); ++r) {
        count[r] = checked_count(lists[r].size(), "pack_records");
        total += lists[r].size();
    }
    std::vector<ParticleRecord> out;
    out.reserve(total);
    for (const auto& list : lists)
        for (const LocalIndex i : list) out.push_back(particles.record(i));
    return out;
}

/// Other ranks owning a cell in the 3^d stencil around cell `c` (each once, ascending).
int stencil_ranks(const Decomposition& dec, const std::array<int, kDim>& c, int self,
                  std::array<int, 27>& out)
{
    static_assert(kDim <= 3, "stencil buffer sized for 3^3 cells");
    const CellGrid& g = dec.grid();
    int n_stencil = 1;
    for (int d = 0; d < kDim; ++d) n_stencil *= 3;
    int n = 0;
    for (int s = 0; s < n_stencil; ++s) {
        std::array<int, kDim> nb{};
        bool inside = true;
        for (int d = 0, rest = s; d < kDim; ++d, rest /= 3) {
            const auto k = static_cast<std::size_t>(d);
            nb[k] = c[k] + rest % 3 - 1;
            inside = inside && nb[k] >= 0 && nb[k] < g.dims[k];
        }
        if (!inside) continue;
        const int owner = dec.cell_owner(g.index(nb));
        if (owner == self) continue;
        const auto end = out.begin() + n;
        if (std::find(out.begin(), end, owner) == end) out[static_cast<std::size_t>(n++)] = owner;
    }
    std::sort(out.begin(), out.begin() + n);
    return n;
}

} // namespace

Halo::Halo(MPI_Comm comm) : comm_(comm)
{
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
}

void Halo::clear_plan()
{
    neighbors_.clear();
    send_.clear();
    recv_offset_.clear();
    recv_count_.clear();
    n_local_ = 0;
    n_ghost_ = 0;
    built_ = false;
}

LocalIndex Halo::exchange(Particles& particles, const Decomposition& decomposition)
{
    require(decomposition.n_ranks() == size_,
            "Halo::exchange: decomposition is for " + std::to_string(decomposition.n_ranks()) +
                " ranks, communicator has " + std::to_string(size_));
    particles.clear_ghosts();
    clear_plan();
    if (size_ == 1) return 0;  // every cell is ours: nothing leaves (owner_of clamps to a cell)

    const LocalIndex n = particles.n_local();
    std::vector<char> keep(static_cast<std::size_t>(n), 1);
    std::vector<std::vector<LocalIndex>> leaving(static_cast<std::size_t>(size_));
    LocalIndex n_sent = 0;
    for (LocalIndex i = 0; i < n; ++i) {
        const int owner = decomposition.owner_of(particles.position[static_cast<std::size_t>(i)]);
        if (owner < 0 || owner >= size_)
            fatal_one("Halo::exchange: particle " +
                      std::to_string(particles.id[static_cast<std::size_t>(i)]) +
                      " maps to invalid rank " + std::to_string(owner));
        if (owner == rank_) continue;
        keep[static_cast<std::size_t>(i)] = 0;
        leaving[static_cast<std::size_t>(owner)].push_back(i);
        ++n_sent;
    }

    std::vector<int> send_count, recv_count;
    const auto out = pack_records(particles, leaving, send_count);
    const auto in = alltoall_records(comm_, kTagMigrate, out, send_count, recv_count);

    particles.compact_owned(keep);
    for (const auto& r : in) particles.push_owned(r);
    return n_sent;
}

void Halo::build(Particles& particles, const Decomposition& decomposition)
{
    require(decomposition.n_ranks() == size_,
            "Halo::build: decomposition is for " + std::to_string(decomposition.n_ranks()) +
                " ranks, communicator has " + std::to_string(size_));
    particles.clear_ghosts();
    clear_plan();
    n_local_ = particles.n_local();
    if (size_ == 1) {  // no other rank: no ghosts, an empty plan
        built_ = true;
        return;
    }

    // Per destination rank, the owned particles it needs, in our order.
    std::vector<std::vector<LocalIndex>> lists(static_cast<std::size_t>(size_));
    std::array<int, 27> targets{};
    for (LocalIndex i = 0; i < n_local_; ++i) {
        const auto c = decomposition.grid().coords(particles.position[static_cast<std::size_t>(i)]);
        const int n_targets = stencil_ranks(decomposition, c, rank_, targets);
        for (int t = 0; t < n_targets; ++t)
            lists[static_cast<std::size_t>(targets[static_cast<std::size_t>(t)])].push_back(i);
    }

    std::vector<int> send_count, recv_count;
    const auto out = pack_records(particles, lists, send_count);
    const auto in = alltoall_records(comm_, kTagGhost, out, send_count, recv_count);
    for (const auto& r : in) particles.push_ghost(r);

    LocalIndex offset = n_local_;
    for (int r = 0; r < size_; ++r) {
        const auto k = static_cast<std::size_t>(r);
        if (send_count[k] == 0 && recv_count[k] == 0) continue;
        neighbors_.push_back(r);
        send_.push_back(std::move(lists[k]));
        recv_offset_.push_back(offset);
        recv_count_.push_back(recv_count[k]);
        offset += recv_count[k];
    }
    n_ghost_ = offset - n_local_;
    built_ = true;
}

std::size_t Halo::n_send() const
{
    std::size_t n = 0;
    for (const auto& s : send_) n += s.size();
    return n;
}

std::size_t Halo::n_recv() const { return static_cast<std::size_t>(n_ghost_); }

std::int64_t Halo::n_global(const Particles& particles) const
{
    std::int64_t n = particles.n_local();
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_INT64_T, MPI_SUM, comm_);
    return n;
}

void Halo::check_layout(std::size_t field_size, const char* what) const
{
    if (!built_) fatal_one(std::string("Halo::") + what + " called before build()");
    const auto expected = static_cast<std::size_t>(n_local_) + static_cast<std::size_t>(n_ghost_);
    if (field_size != expected)
        fatal_one(std::string("Halo::") + what + ": field has " + std::to_string(field_size) +
                  " entries, the halo plan expects " + std::to_string(expected));
}

namespace {

/// How one field element travels: `n` items of `type`.
template <class T> struct MpiItem;
template <> struct MpiItem<Real> {
    static MPI_Datatype type() { return MPI_DOUBLE; }
    static constexpr int n = 1;
};
template <> struct MpiItem<VecD> {
    static MPI_Datatype type() { return MPI_DOUBLE; }
    static constexpr int n = kDim;
};
template <> struct MpiItem<std::int64_t> {
    static MPI_Datatype type() { return MPI_INT64_T; }
    static constexpr int n = 1;
};
template <> struct MpiItem<std::uint8_t> {
    static MPI_Datatype type() { return MPI_UINT8_T; }
    static constexpr int n = 1;
};

} // namespace

template <class T> void Halo::forward_impl(std::vector<T>& field) const
{
    check_layout(field.size(), "forward");
    using Item = MpiItem<T>;
    const std::size_t need = n_send() * sizeof(T);
    if (send_buffer_.size() < need) send_buffer_.resize(need);
    requests_.clear();

    // Receives land straight in the ghost slots (contiguous per source rank).
    for (std::size_t k = 0; k < neighbors_.size(); ++k) {
        if (recv_count_[k] == 0) continue;
        requests_.emplace_back();
        MPI_Irecv(field.data() + recv_offset_[k],
                  checked_count(static_cast<std::size_t>(recv_count_[k]) * Item::n, "forward"),
                  Item::type(), neighbors_[k], kTagForward, comm_, &requests_.back());
    }
    std::size_t offset = 0;
    for (std::size_t k = 0; k < neighbors_.size(); ++k) {
        const auto& list = send_[k];
        if (list.empty()) continue;
        unsigned char* start = send_buffer_.data() + offset;
        for (const LocalIndex i : list) {
            std::memcpy(send_buffer_.data() + offset, &field[static_cast<std::size_t>(i)],
                        sizeof(T));
            offset += sizeof(T);
        }
        requests_.emplace_back();
        MPI_Isend(start, checked_count(list.size() * Item::n, "forward"), Item::type(),
                  neighbors_[k], kTagForward, comm_, &requests_.back());
    }
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
}

void Halo::forward(std::vector<Real>& field) const { forward_impl(field); }
void Halo::forward(std::vector<VecD>& field) const { forward_impl(field); }
void Halo::forward(std::vector<std::int64_t>& field) const { forward_impl(field); }
void Halo::forward(std::vector<std::uint8_t>& field) const { forward_impl(field); }

void Halo::reverse_add(std::vector<Real>& field) const
{
    check_layout(field.size(), "reverse_add");
    const std::size_t need = n_send();
    if (reverse_buffer_.size() < need) reverse_buffer_.resize(need);
    requests_.clear();

    // The owner receives one value per particle it sent, in its send-list order.
    std::size_t offset = 0;
    for (std::size_t k = 0; k < neighbors_.size(); ++k) {
        if (send_[k].empty()) continue;
        requests_.emplace_back();
        MPI_Irecv(reverse_buffer_.data() + offset, checked_count(send_[k].size(), "reverse_add"),
                  MPI_DOUBLE, neighbors_[k], kTagReverse, comm_, &requests_.back());
        offset += send_[k].size();
    }
    for (std::size_t k = 0; k < neighbors_.size(); ++k) {
        if (recv_count_[k] == 0) continue;
        requests_.emplace_back();
        MPI_Isend(field.data() + recv_offset_[k], recv_count_[k], MPI_DOUBLE, neighbors_[k],
                  kTagReverse, comm_, &requests_.back());
    }
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);

    offset = 0;
    for (std::size_t k = 0; k < neighbors_.size(); ++k)
        for (const LocalIndex i : send_[k])
            field[static_cast<std::size_t>(i)] += reverse_buffer_[offset++];
}

} // namespace mpsflow
