using System;
using Mfp;

public static class Example
{
    public static void Main()
    {
        using (Ground ground = new Ground()) // the reference ground: a level plane at y = 0
        using (Context context = new Context(ground)) // or new Context(myRaycaster): an IRaycaster
        {
            ground.AddPlane(FixedVector3.FromDoubles(0, 0, 0), FixedVector3.FromDoubles(0, 1, 0));
            Character hero = context.CreateCharacter(new[] { LimbDef.Default(Limb.LeftFoot) });

            FrameInput input = FrameInput.Create(Fixed.FromDouble(1.0 / 60));
            LimbPose pose = input[Limb.LeftFoot];
            pose.FootPosition = FixedVector3.FromDoubles(0, 0.08, 0);
            pose.FootRotation = FixedQuaternion.Identity;
            pose.KneePosition = FixedVector3.FromDoubles(0, 0.5, 0);
            pose.HipPosition = FixedVector3.FromDoubles(0, 0.95, 0);
            input[Limb.LeftFoot] = pose;
            input.RootRotation = FixedQuaternion.Identity;

            FrameOutput output = FrameOutput.Create();
            for (int frame = 0; frame < 30; ++frame) hero.Step(ref input, ref output); // throws MfpException
            LimbOutput placed = output[Limb.LeftFoot];
            Console.WriteLine(string.Format(System.Globalization.CultureInfo.InvariantCulture,
                "placed ankle y = {0:F4}, ik weight {1:F2}", placed.IkPosition.Y.ToDouble(), placed.IkWeight.ToDouble()));
        }
    }
}
