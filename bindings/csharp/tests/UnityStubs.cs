// The few UnityEngine types the example adapter (Runtime/Unity/MfpFootPlacer.cs) and the name
// clash test (UnityNameClashTests.cs) use, with their Unity signatures and no behaviour, so the
// adapter type-checks here without Unity. Nothing in this file is Unity, and nothing in it does
// anything (the clash test only reads fields it set).
using System;

namespace UnityEngine
{
    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
    }

    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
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

    public struct RaycastHit
    {
        public float distance { get { return 0; } }
        public Vector3 point { get { return default(Vector3); } }
        public Vector3 normal { get { return default(Vector3); } }
    }

    public enum HumanBodyBones { LeftUpperLeg = 1, RightUpperLeg = 2, LeftLowerLeg = 3, RightLowerLeg = 4, LeftFoot = 5, RightFoot = 6 }
    public enum AvatarIKGoal { LeftFoot = 0, RightFoot = 1, LeftHand = 2, RightHand = 3 }
    public enum AvatarIKHint { LeftKnee = 0, RightKnee = 1, LeftElbow = 2, RightElbow = 3 }

    public class Object { }
    public class Component : Object
    {
        public Transform transform { get { return null; } }
        public T GetComponent<T>() { return default(T); }
    }
    public class Behaviour : Component { }
    public class MonoBehaviour : Behaviour { }

    public class Transform : Component
    {
        public Vector3 position { get; set; }
        public Quaternion rotation { get; set; }
    }

    public class Animator : Behaviour
    {
        public Vector3 bodyPosition { get; set; }
        public Transform GetBoneTransform(HumanBodyBones bone) { return null; }
        public void SetIKPosition(AvatarIKGoal goal, Vector3 position) { }
        public void SetIKRotation(AvatarIKGoal goal, Quaternion rotation) { }
        public void SetIKPositionWeight(AvatarIKGoal goal, float weight) { }
        public void SetIKRotationWeight(AvatarIKGoal goal, float weight) { }
        public void SetIKHintPosition(AvatarIKHint hint, Vector3 position) { }
        public void SetIKHintPositionWeight(AvatarIKHint hint, float weight) { }
    }

    public static class Physics
    {
        public static bool Raycast(Vector3 origin, Vector3 direction, out RaycastHit hitInfo, float maxDistance, int layerMask)
        {
            hitInfo = default(RaycastHit);
            return false;
        }
    }

    public static class Time { public static float deltaTime { get { return 0; } } }
    public static class Mathf { public static float Clamp(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; } }
    public static class Debug { public static void DrawLine(Vector3 start, Vector3 end, Color color) { } }

    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public sealed class RequireComponent : Attribute { public RequireComponent(Type type) { } }
}
