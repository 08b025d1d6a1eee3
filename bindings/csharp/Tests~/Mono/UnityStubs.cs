// The few UnityEngine types the Unity adapter (Runtime/Unity/*.cs) and the name clash test
// (UnityNameClashTests.cs) use, with their Unity signatures, so the adapter compiles here without
// Unity. Nothing in this file is Unity. Where a test drives the adapter, a stub has the least
// behaviour Unity's type has for it: an Animator keeps the IK goals set on it (as Unity's does
// within a frame), a batch of RaycastCommands (SpherecastCommands) is answered by StubScene.Cast
// (StubScene.SphereCast) when its JobHandle is completed, a hit's rigidbody reports a velocity, and a GameObject finds its components. Members only tests use are marked "stub:".
using System;
using UnityEngine;

namespace Unity.Collections
{
    /// <summary>Unity's allocator kinds; the stubs ignore the kind.</summary>
    public enum Allocator { Invalid = 0, None = 1, Temp = 2, TempJob = 3, Persistent = 4 }

    /// <summary>Whether a new NativeArray is zeroed.</summary>
    public enum NativeArrayOptions { UninitializedMemory = 0, ClearMemory = 1 }

    /// <summary>A managed stand-in for Unity's native buffer: one array allocated at construction.</summary>
    public struct NativeArray<T> : IDisposable where T : struct
    {
        private T[] buffer;
        private int offset, length;
        private bool owner;

        public NativeArray(int length, Allocator allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory)
        {
            buffer = new T[length];
            offset = 0;
            this.length = length;
            owner = true;
            StubNativeMemory.Live++;
        }

        public int Length { get { return length; } }
        public bool IsCreated { get { return buffer != null; } }

        public T this[int index]
        {
            get { return buffer[Index(index)]; }
            set { buffer[Index(index)] = value; }
        }

        /// <summary>A view of [start, start + length) of this array, sharing its memory.</summary>
        public NativeArray<T> GetSubArray(int start, int length)
        {
            if (start < 0 || length < 0 || start + length > this.length) throw new ArgumentOutOfRangeException("length");
            NativeArray<T> view = this;
            view.offset = offset + start;
            view.length = length;
            view.owner = false;
            return view;
        }

        public void Dispose()
        {
            if (buffer == null) throw new ObjectDisposedException("NativeArray");
            if (!owner) throw new InvalidOperationException("a sub-array cannot be disposed");
            buffer = null;
            StubNativeMemory.Live--;
        }

        private int Index(int index)
        {
            if (buffer == null) throw new ObjectDisposedException("NativeArray");
            if (index < 0 || index >= length) throw new IndexOutOfRangeException();
            return offset + index;
        }
    }

    /// <summary>stub: how many NativeArrays are created and not yet disposed.</summary>
    public static class StubNativeMemory { public static int Live; }
}

namespace Unity.Jobs
{
    using Unity.Collections;

    /// <summary>A scheduled job. The stubs run a raycast batch in Complete, so that results read
    /// before Complete are still the previous ones (as in Unity, where they are not ready).</summary>
    public struct JobHandle
    {
        internal NativeArray<RaycastCommand> Commands;
        internal NativeArray<SpherecastCommand> SphereCommands;
        internal NativeArray<RaycastHit> Results;

        public void Complete()
        {
            RaycastHit hit;
            for (int i = 0; Commands.IsCreated && i < Commands.Length; ++i)
                Results[i] = StubScene.Cast != null && StubScene.Cast(Commands[i], out hit) ? hit : Miss(Commands[i].from, Commands[i].direction);
            for (int i = 0; SphereCommands.IsCreated && i < SphereCommands.Length; ++i)
            {
                SpherecastCommand c = SphereCommands[i];
                Results[i] = StubScene.SphereCast != null && StubScene.SphereCast(c, out hit) ? hit : Miss(c.origin, c.direction);
            }
            Commands = default(NativeArray<RaycastCommand>);
            SphereCommands = default(NativeArray<SpherecastCommand>);
        }

        // A batch of count commands into results, once dependsOn has run (its commands set by the caller).
        internal static JobHandle StubScheduled(int count, NativeArray<RaycastHit> results, JobHandle dependsOn)
        {
            if (results.Length < count) throw new ArgumentException("results is shorter than commands");
            dependsOn.Complete();
            JobHandle job = default(JobHandle);
            job.Results = results;
            return job;
        }

        // Unity defines only a miss's collider (null): the rest here looks like a hit 0.3 m along
        // the ray, so that a caster reading a miss as a hit shows.
        private static RaycastHit Miss(Vector3 from, Vector3 direction)
        {
            Vector3 point = new Vector3(from.x + 0.3f * direction.x, from.y + 0.3f * direction.y, from.z + 0.3f * direction.z);
            return RaycastHit.StubHit(null, 0.3f, point, new Vector3(0, 1, 0));
        }
    }
}

namespace UnityEngine
{
    using Unity.Collections;
    using Unity.Jobs;

    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
        public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
    }

    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quaternion identity { get { return new Quaternion(0, 0, 0, 1); } }

        /// <summary>The rotation b, then a (the Hamilton product a b).</summary>
        public static Quaternion operator *(Quaternion a, Quaternion b)
        {
            return new Quaternion(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                                  a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
        }

        /// <summary>v rotated by the unit quaternion q: q v conj(q).</summary>
        public static Vector3 operator *(Quaternion q, Vector3 v)
        {
            Quaternion r = q * new Quaternion(v.x, v.y, v.z, 0) * new Quaternion(-q.x, -q.y, -q.z, q.w);
            return new Vector3(r.x, r.y, r.z);
        }
    }

    public struct Color
    {
        public float r, g, b, a;
        public Color(float r, float g, float b, float a) { this.r = r; this.g = g; this.b = b; this.a = a; }
    }

    // Unity has its own Ray: kept here so that a name clash with an Mfp type would show (Mfp's is
    // GroundRay for that reason).
    public struct Ray
    {
        public Vector3 origin, direction;
    }

    public class Collider : Component
    {
        /// <summary>The Rigidbody the collider is attached to, or null (static geometry).</summary>
        public Rigidbody attachedRigidbody { get; set; }
    }

    /// <summary>A physics body; the stub moves at one linear velocity, without spin.</summary>
    public class Rigidbody : Component
    {
        /// <summary>stub: the body's velocity, m/s.</summary>
        public Vector3 StubVelocity;
        /// <summary>The velocity of the body at worldPoint (with no spin, its velocity).</summary>
        public Vector3 GetPointVelocity(Vector3 worldPoint) { return StubVelocity; }
    }

    /// <summary>One raycast result; collider null means no hit.</summary>
    public struct RaycastHit
    {
        private Collider hitCollider;
        public Collider collider { get { return hitCollider; } }
        /// <summary>The Rigidbody of the collider hit, or null.</summary>
        public Rigidbody rigidbody { get { return hitCollider != null ? hitCollider.attachedRigidbody : null; } }
        public float distance { get; set; }
        public Vector3 point { get; set; }
        public Vector3 normal { get; set; }

        /// <summary>stub: a hit on collider (Unity fills hits natively).</summary>
        public static RaycastHit StubHit(Collider collider, float distance, Vector3 point, Vector3 normal)
        {
            RaycastHit h = default(RaycastHit);
            h.hitCollider = collider;
            h.distance = distance;
            h.point = point;
            h.normal = normal;
            return h;
        }
    }

    /// <summary>One ray of a batch (Unity 2019.3 - 2022.1's constructor with a layer mask).</summary>
    public struct RaycastCommand
    {
        public Vector3 from { get; set; }
        public Vector3 direction { get; set; }
        public float distance { get; set; }
        public int layerMask { get; set; }
        public int maxHits { get; set; }

        public RaycastCommand(Vector3 from, Vector3 direction, float distance = float.MaxValue, int layerMask = -5, int maxHits = 1)
        {
            this.from = from;
            this.direction = direction;
            this.distance = distance;
            this.layerMask = layerMask;
            this.maxHits = maxHits;
        }

        /// <summary>Casts commands into results (results[i] answers commands[i] when maxHits is 1).</summary>
        public static JobHandle ScheduleBatch(NativeArray<RaycastCommand> commands, NativeArray<RaycastHit> results,
                                              int minCommandsPerJob, JobHandle dependsOn = default(JobHandle))
        {
            StubScene.Batches++;
            JobHandle job = JobHandle.StubScheduled(commands.Length, results, dependsOn);
            job.Commands = commands;
            return job;
        }
    }

    /// <summary>One sphere cast of a batch (Unity 2019.3 - 2022.1's constructor with a layer mask).</summary>
    public struct SpherecastCommand
    {
        public Vector3 origin { get; set; }
        public float radius { get; set; }
        public Vector3 direction { get; set; }
        public float distance { get; set; }
        public int layerMask { get; set; }

        public SpherecastCommand(Vector3 origin, float radius, Vector3 direction, float distance = float.MaxValue, int layerMask = -5)
        {
            this.origin = origin;
            this.radius = radius;
            this.direction = direction;
            this.distance = distance;
            this.layerMask = layerMask;
        }

        /// <summary>Casts commands into results (results[i] answers commands[i]).</summary>
        public static JobHandle ScheduleBatch(NativeArray<SpherecastCommand> commands, NativeArray<RaycastHit> results,
                                              int minCommandsPerJob, JobHandle dependsOn = default(JobHandle))
        {
            StubScene.SphereBatches++;
            JobHandle job = JobHandle.StubScheduled(commands.Length, results, dependsOn);
            job.SphereCommands = commands;
            return job;
        }
    }

    /// <summary>stub: the scene a raycast batch is cast against, which a test supplies.</summary>
    public static class StubScene
    {
        /// <summary>Answers one command: true and the hit, or false for a miss.</summary>
        public delegate bool Caster(RaycastCommand command, out RaycastHit hit);
        public static Caster Cast;
        /// <summary>Answers one sphere command: true and the hit, or false for a miss.</summary>
        public delegate bool SphereCaster(SpherecastCommand command, out RaycastHit hit);
        public static SphereCaster SphereCast;
        /// <summary>How many sphere batches were scheduled.</summary>
        public static int SphereBatches;
        /// <summary>How many batches were scheduled.</summary>
        public static int Batches;
    }

    public enum HumanBodyBones { LeftUpperLeg = 1, RightUpperLeg = 2, LeftLowerLeg = 3, RightLowerLeg = 4, LeftFoot = 5, RightFoot = 6 }
    public enum AvatarIKGoal { LeftFoot = 0, RightFoot = 1, LeftHand = 2, RightHand = 3 }
    public enum AvatarIKHint { LeftKnee = 0, RightKnee = 1, LeftElbow = 2, RightElbow = 3 }

    public class Object { }

    /// <summary>Holds components; AddComponent as in Unity.</summary>
    public sealed class GameObject : Object
    {
        private readonly System.Collections.Generic.List<Component> components = new System.Collections.Generic.List<Component>();

        public GameObject() { AddComponent<Transform>(); }

        public Transform transform { get { return GetComponent<Transform>(); } }

        public T AddComponent<T>() where T : Component, new()
        {
            T c = new T();
            c.Attach(this);
            components.Add(c);
            return c;
        }

        public T GetComponent<T>()
        {
            foreach (Component c in components)
                if (c is T) return (T)(object)c;
            return default(T);
        }
    }

    public class Component : Object
    {
        private GameObject owner;
        internal void Attach(GameObject gameObject) { owner = gameObject; }
        public GameObject gameObject { get { return owner; } }
        public Transform transform { get { return owner != null ? owner.transform : null; } }
        public T GetComponent<T>() { return owner != null ? owner.GetComponent<T>() : default(T); }
    }
    public class Behaviour : Component { }
    public class MonoBehaviour : Behaviour { }

    public class Transform : Component
    {
        public Vector3 position { get; set; }
        public Quaternion rotation { get; set; }
    }

    /// <summary>Keeps the IK goals, hints and weights set on it, and the bones a test gives it.</summary>
    public class Animator : Behaviour
    {
        private readonly Vector3[] goalPositions = new Vector3[4], hintPositions = new Vector3[4];
        private readonly Quaternion[] goalRotations = new Quaternion[4];
        private readonly float[] positionWeights = new float[4], rotationWeights = new float[4], hintWeights = new float[4];
        private readonly Transform[] bones = new Transform[7];

        public Vector3 bodyPosition { get; set; }
        public Quaternion bodyRotation { get; set; }
        public Transform GetBoneTransform(HumanBodyBones bone) { return bones[(int)bone]; }
        public Vector3 GetIKPosition(AvatarIKGoal goal) { return goalPositions[(int)goal]; }
        public Quaternion GetIKRotation(AvatarIKGoal goal) { return goalRotations[(int)goal]; }
        public float GetIKPositionWeight(AvatarIKGoal goal) { return positionWeights[(int)goal]; }
        public float GetIKRotationWeight(AvatarIKGoal goal) { return rotationWeights[(int)goal]; }
        public Vector3 GetIKHintPosition(AvatarIKHint hint) { return hintPositions[(int)hint]; }
        public float GetIKHintPositionWeight(AvatarIKHint hint) { return hintWeights[(int)hint]; }
        public void SetIKPosition(AvatarIKGoal goal, Vector3 position) { goalPositions[(int)goal] = position; }
        public void SetIKRotation(AvatarIKGoal goal, Quaternion rotation) { goalRotations[(int)goal] = rotation; }
        public void SetIKPositionWeight(AvatarIKGoal goal, float weight) { positionWeights[(int)goal] = weight; }
        public void SetIKRotationWeight(AvatarIKGoal goal, float weight) { rotationWeights[(int)goal] = weight; }
        public void SetIKHintPosition(AvatarIKHint hint, Vector3 position) { hintPositions[(int)hint] = position; }
        public void SetIKHintPositionWeight(AvatarIKHint hint, float weight) { hintWeights[(int)hint] = weight; }
        /// <summary>stub: the bone GetBoneTransform returns (Unity's come from the Avatar).</summary>
        public void StubSetBone(HumanBodyBones bone, Transform transform) { bones[(int)bone] = transform; }
    }

    public static class Time
    {
        /// <summary>stub: what deltaTime returns.</summary>
        public static float StubDeltaTime;
        public static float deltaTime { get { return StubDeltaTime; } }
    }
    public static class Mathf { public static float Clamp(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; } }
    public static class Debug
    {
        /// <summary>stub: how many lines were drawn.</summary>
        public static int StubLinesDrawn;
        public static void DrawLine(Vector3 start, Vector3 end, Color color) { StubLinesDrawn++; }
    }

    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public sealed class RequireComponent : Attribute { public RequireComponent(Type type) { } }

    /// <summary>Shows a field's help in the Inspector.</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class TooltipAttribute : Attribute
    {
        public readonly string tooltip;
        public TooltipAttribute(string tooltip) { this.tooltip = tooltip; }
    }

    /// <summary>Makes a private field serialized (shown in the Inspector).</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class SerializeField : Attribute { }
}
