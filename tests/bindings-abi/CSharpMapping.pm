# How the C# binding spells mfp.h: the fixed rules tests/check-bindings-abi.pl holds it to.
# Names
#   constant   MFP_X keeps its C name, as a public const of class Native (NativeConstants.cs).
#   function   keeps its C name ([DllImport] in class Native); parameter names are free.
#   struct     mfp_x is the struct AbiCheck.cs checks as MFP_TYPE_X (CheckSize(MFP_TYPE_X, "Name",
#              ...)), so the start-up size check and this one agree on which struct is which;
#              a struct without an MFP_TYPE_ id would be PascalCase(x).
#   field      snake_case -> PascalCase (ik_hint_offset -> IkHintOffset), with Is in front when
#              that is the name of one of those structs (hit -> IsHit: C# cannot have a field
#              Hit.Hit, and DebugRay's follows it). An array of MFP_LIMB_COUNT elements is indexed
#              by limb id: one field per id, named after the MFP_LIMB_* constants in value order
#              (LeftFoot, RightFoot, LeftHand, RightHand), which keeps the struct blittable;
#              any other array name[N] would be the N fields Name0 .. Name{N-1}.
#   handle     an opaque mfp_x is the SafeHandle PascalCase(x)Handle (ContextHandle).
#   typedef    a scalar typedef mfp_x is its scalar, or the C# type PascalCase(x) if there is one
#              (Fixed: a struct of one field of that scalar; Status: an enum of it); a function
#              pointer typedef mfp_x is the delegate PascalCase(x) (RaycastFn).
# Types (left: Header.pm's spelling; right: what the binding may write)
#   i32 int or an int enum of the binding (Limb, RayKind, ...); u32 uint; u64 ulong;
#   usize UIntPtr; f32 float; f64 double; c_char sbyte or byte; a struct by value its C# struct.
#   A function pointer, or a function-pointer typedef: IntPtr, or that typedef's delegate.
#   A pointer: IntPtr, and
#     to an opaque struct  its handle;
#     to void              byte*, void*, or a handle (a user pointer that is an mfp object, as
#                          mfp_ground_raycast's ground);
#     to const char        string, byte*, sbyte*;
#     to a pointer         IntPtr*, ref IntPtr, and out IntPtr unless the pointee is const;
#     to anything else T   T*, T[], ref T, and in T if T is const or out T if it is not.
#   A field or a return value takes only IntPtr and the T* forms (no ref, out, in or T[]).
package CSharpMapping;
use strict;
use warnings;
use Text;

my %SCALAR = (i32 => 'int', u32 => 'uint', u64 => 'ulong', usize => 'UIntPtr', f32 => 'float',
              f64 => 'double', void => 'void');

sub new {
    my ($class, $h, $cs) = @_;
    my $self = bless { h => $h, cs => $cs, struct_name => {} }, $class;
    for my $c (@{ $h->{struct_order} }) {
        my $id = 'MFP_TYPE_' . uc($c =~ s/^mfp_//r);
        $self->{struct_name}{$c} = $cs->{abi_names}{$id} // Text::pascal($c =~ s/^mfp_//r);
    }
    $self->{is_struct} = { map { $_ => 1 } values %{ $self->{struct_name} } };
    my %limb = map { /^MFP_LIMB_(\w+)$/ && $1 ne 'COUNT' ? (Text::pascal($1) => $h->{consts}{$_}) : () } keys %{ $h->{consts} };
    $self->{limb_fields} = [sort { $limb{$a} <=> $limb{$b} } keys %limb];
    $self->{handles} = [map { handle($_) } sort keys %{ $h->{opaque} }];
    return $self;
}

sub handle { return Text::pascal($_[0] =~ s/^mfp_//r) . 'Handle' }

sub struct_name { return $_[0]{struct_name}{ $_[1] } }

# mfp.h's fields of struct $c as the C# struct should have them: [C# name, type, C name].
sub expected_fields {
    my ($self, $c) = @_;
    my @fields;
    for my $f (@{ $self->{h}{structs}{$c} }) {
        my ($name, $type) = @$f;
        my $pascal = Text::pascal($name);
        $pascal = "Is$pascal" if $self->{is_struct}{$pascal};
        if ($type =~ /^\[(.*); (\d+)\]$/) {
            my ($elem, $n) = ($1, $2);
            my @names = $n == ($self->{h}{consts}{MFP_LIMB_COUNT} // -1) ? @{ $self->{limb_fields} }
                                                                          : map { "$pascal$_" } 0 .. $n - 1;
            push @fields, map { [$names[$_], $elem, "$name\[$_\]"] } 0 .. $n - 1;
        } else {
            push @fields, [$pascal, $type, $name];
        }
    }
    return @fields;
}

# What C# may write for a type in a role ('field', 'param' or 'return').
sub accepts {
    my ($self, $type, $role) = @_;
    my $typedef = $self->{h}{typedefs}{$type};
    if ($type =~ /^fn\(/ || ($typedef && $typedef =~ /^fn\(/)) {
        return ('IntPtr', $typedef ? Text::pascal($type =~ s/^mfp_//r) : ());
    }
    return $self->value_types($type) unless $type =~ /^\*(const|mut) (.*)$/;
    my ($const, $pointee) = ($1 eq 'const', $2);
    my @forms;
    if ($self->{h}{opaque}{$pointee}) { @forms = (handle($pointee)) }
    elsif ($pointee eq 'void') { @forms = ('byte*', 'void*', @{ $self->{handles} }) }
    elsif ($pointee eq 'c_char') { @forms = ('string', 'byte*', 'sbyte*') }
    elsif ($pointee =~ /^\*/) { @forms = ('IntPtr*', 'ref IntPtr', $const ? () : 'out IntPtr') }
    else {
        @forms = map { ("$_*", "$_\[]", "ref $_", $const ? "in $_" : "out $_") } $self->value_types($pointee);
    }
    @forms = grep { !/^(?:ref|out|in) |\[\]$/ } @forms if $role ne 'param';
    return ('IntPtr', @forms);
}

sub value_types {
    my ($self, $type) = @_;
    my ($h, $cs) = @{$self}{qw(h cs)};
    return $self->{struct_name}{$type} if $h->{structs}{$type};
    if (defined(my $under = $h->{typedefs}{$type})) {
        my $own = Text::pascal($type =~ s/^mfp_//r);
        return ($SCALAR{$under} // $under, $cs->{structs}{$own} || $cs->{enums}{$own} ? $own : ());
    }
    return ('int', sort grep { $cs->{enums}{$_} eq 'int' } keys %{ $cs->{enums} }) if $type eq 'i32';
    return ('sbyte', 'byte') if $type eq 'c_char';
    return $SCALAR{$type} // "(no C# type for $type)";
}

1;
