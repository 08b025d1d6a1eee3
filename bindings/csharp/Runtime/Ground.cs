using System;

namespace Mfp
{
    /// <summary>
    /// The library's deterministic reference ray caster over planes, boxes, heightfields and
    /// triangle meshes on layers 0..31 (mfp_ground_*). It is an <see cref="IRaycaster"/>, so a
    /// <see cref="Context"/> can cast its rays against it directly: the binding's trampoline then
    /// calls mfp_ground_raycast on the native arrays, without copying.
    /// </summary>
    public sealed class Ground : IDisposable, IRaycaster, IUnsafeRaycaster
    {
        private readonly GroundHandle handle;

        /// <summary>An empty ground using malloc/free.</summary>
        public Ground() : this(null) { }

        /// <summary>An empty ground using allocator (null: malloc/free); its functions must
        /// outlive the ground.</summary>
        public unsafe Ground(NativeAllocator? allocator)
        {
            Native.EnsureAbi();
            NativeAllocator copy = allocator.GetValueOrDefault();
            IntPtr ptr;
            MfpException.Check(Native.mfp_ground_create(allocator.HasValue ? (IntPtr)(&copy) : IntPtr.Zero, out ptr),
                               "mfp_ground_create");
            handle = new GroundHandle(ptr);
        }

        /// <summary>The native handle, for the raw layer (<see cref="Native"/>).</summary>
        public GroundHandle Handle { get { return handle; } }

        /// <summary>Destroys the ground. A context still using it then fails its steps with
        /// ObjectDisposedException.</summary>
        public void Dispose() { handle.Dispose(); }

        /// <summary>Adds a two-sided plane through point with this normal (any non-zero direction).</summary>
        public void AddPlane(FixedVector3 point, FixedVector3 normal, int layer = 0)
        {
            MfpException.Check(Native.mfp_ground_add_plane(Live(), point, normal, layer), "mfp_ground_add_plane");
        }

        /// <summary>Adds a box (half extents > 0 on each axis).</summary>
        public void AddBox(FixedVector3 center, FixedVector3 halfExtents, FixedQuaternion rotation, int layer = 0)
        {
            MfpException.Check(Native.mfp_ground_add_box(Live(), center, halfExtents, rotation, layer), "mfp_ground_add_box");
        }

        /// <summary>Adds a y-up heightfield: vertex (c, r) at origin + (c * cellSize,
        /// heights[r * columns + c], r * cellSize). heights must hold columns * rows values.</summary>
        public unsafe void AddHeightfield(FixedVector3 origin, Fixed cellSize, int columns, int rows, Fixed[] heights, int layer = 0)
        {
            if (heights == null) throw new ArgumentNullException("heights");
            // The native side reads columns * rows values: never let it read past the array.
            if (columns > 0 && rows > 0 && (long)columns * rows > heights.Length)
                throw new ArgumentException("heights holds fewer than columns * rows values", "heights");
            fixed (Fixed* h = heights)
            {
                Fixed dummy = Fixed.Zero;
                MfpException.Check(Native.mfp_ground_add_heightfield(Live(), origin, cellSize.Raw, columns, rows, h != null ? h : &dummy, layer),
                                   "mfp_ground_add_heightfield");
            }
        }

        /// <summary>Adds indices.Length / 3 triangles over vertices.</summary>
        public unsafe void AddTriangles(FixedVector3[] vertices, int[] indices, int layer = 0)
        {
            if (vertices == null) throw new ArgumentNullException("vertices");
            if (indices == null) throw new ArgumentNullException("indices");
            fixed (FixedVector3* v = vertices)
            fixed (int* i = indices)
            {
                FixedVector3 noVertex = default(FixedVector3);
                int noIndex = 0;
                MfpException.Check(Native.mfp_ground_add_triangles(Live(), v != null ? v : &noVertex, vertices.Length,
                                                                   i != null ? i : &noIndex, indices.Length, layer),
                                   "mfp_ground_add_triangles");
            }
        }

        /// <summary>Sets the velocity (m/s, each component within +-MFP_MAX_LENGTH) that hits on a shape
        /// report as <see cref="GroundHit.SurfaceVelocity"/>: a moving platform. Shapes are numbered in
        /// the order they were added, from 0, whatever their kind; every shape starts at zero. It does not
        /// move the shape (<see cref="MoveShape"/> does). MfpException (InvalidArg: no such shape; Range)
        /// and nothing changed on bad input.</summary>
        public void SetVelocity(int shape, FixedVector3 velocity)
        {
            MfpException.Check(Native.mfp_ground_set_velocity(Live(), shape, velocity), "mfp_ground_set_velocity");
        }

        /// <summary>Moves a shape (numbered as for <see cref="SetVelocity"/>) by delta, for tools and tests
        /// that animate a platform. MfpException (Range, the shape unmoved, when any of its points would
        /// leave +-MFP_MAX_COORDINATE; InvalidArg: no such shape).</summary>
        public void MoveShape(int shape, FixedVector3 delta)
        {
            MfpException.Check(Native.mfp_ground_move_shape(Live(), shape, delta), "mfp_ground_move_shape");
        }

        /// <summary>Casts rays[i] into hits[i], i &lt; count (the safe API). A ray with a Radius above 0 sweeps
        /// a sphere.</summary>
        public unsafe bool Raycast(GroundRay[] rays, GroundHit[] hits, int count)
        {
            if (rays == null) throw new ArgumentNullException("rays");
            if (hits == null) throw new ArgumentNullException("hits");
            if (count < 0 || count > rays.Length || count > hits.Length) throw new ArgumentOutOfRangeException("count");
            if (count == 0) return true;
            fixed (GroundRay* r = rays)
            fixed (GroundHit* h = hits)
                return Raycast(r, h, count);
        }

        /// <summary>Casts rays[i] into hits[i], i &lt; count, on native arrays.</summary>
        public unsafe bool Raycast(GroundRay* rays, GroundHit* hits, int count)
        {
            return Native.mfp_ground_raycast(rays, hits, count, Live()) == 0;
        }

        private GroundHandle Live()
        {
            if (handle.IsClosed) throw new ObjectDisposedException("Ground");
            return handle;
        }
    }
}
