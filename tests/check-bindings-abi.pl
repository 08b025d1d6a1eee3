#!/usr/bin/perl
# Holds the Rust and C# bindings' hand-written copies of the C ABI to capi/include/mfp.h.
#   perl tests/check-bindings-abi.pl HEADER RUST_SYS_DIR CSHARP_RUNTIME_DIR
# From the header (tests/bindings-abi/Header.pm) it takes every #define MFP_* with a value (and
# enum values; a struct size written as where a field ends, offsetof + sizeof, as that field),
# every struct's fields in order with their types, every function's return and
# parameter types, the opaque structs and the typedefs. It skips only function-like macros,
# MFP_API (the dllexport/dllimport/visibility attribute, not a value) and the valueless include
# guard, and says so. Then:
#   Rust (bindings/rust/mfp-sys/src, RustSys.pm) keeps the C names and spells each C type one way
#     (int32_t i32, const T * *const T, T x[N] [T; N], ... see Header.pm): constants must have
#     the header's values (a struct size, the end of the same field, offset_of! + size_of of its
#     type), #[repr(C)] structs the same fields in the same order with the same
#     types, extern "C" fns the same types, pub types the same as the typedefs.
#   C# (bindings/csharp/Runtime, CSharpRuntime.pm) is held to the same items through the
#     fixed name and type rules of tests/bindings-abi/CSharpMapping.pm.
# Every difference is one line naming the item and the file; so is every MFP_ constant, struct
# or function a binding has and the header does not. Exit 1 on any.
use strict;
use warnings;
use File::Basename qw(dirname);
use lib dirname(__FILE__) . '/bindings-abi';   # (FindBin is not in perl-base)
use Text;
use Header;
use RustSys;
use CSharpRuntime;
use CSharpMapping;

@ARGV == 3 or die "usage: $0 HEADER RUST_SYS_DIR CSHARP_RUNTIME_DIR\n";
my ($header_path, $rust_dir, $cs_dir) = @ARGV;
my $h = Header::read($header_path);
my $rust = RustSys::read($rust_dir);
my $cs = CSharpRuntime::read($cs_dir);
my $map = CSharpMapping->new($h, $cs);

# A binding as the shared checks see it: its items, where they are, how its types are judged.
my %rust_view = (
    label => 'Rust', model => $rust,
    fields_of => sub { $rust->{structs}{ $_[0] } },
    file_of_struct => sub { $rust->{file}{ $_[0] } },
    name_of => sub { $_[0] },
    expected_fields => sub { map { [$_->[0], $_->[1], $_->[0]] } @{ $h->{structs}{ $_[0] } } },
    accepts => sub { ($_[0]) },
);
my %cs_view = (
    label => 'C#', model => $cs,
    fields_of => sub { my $s = $cs->{structs}{ $map->struct_name($_[0]) }; $s && $s->{fields} },
    file_of_struct => sub { $cs->{file}{ $map->struct_name($_[0]) } },
    name_of => sub { $map->struct_name($_[0]) },
    expected_fields => sub { $map->expected_fields($_[0]) },
    accepts => sub { $map->accepts(@_) },
);

my @problems = map { "mfp.h ($header_path): $_" } @{ $h->{errors} };
for my $v (\%rust_view, \%cs_view) {
    push @problems, map { "$v->{label}: $_" } @{ $v->{model}{errors} };
    push @problems, check_constants($v), check_layouts($v), check_structs($v), check_functions($v);
}
push @problems, check_rust_types(), check_csharp_types(), check_csharp_enums(), check_csharp_fn_pointers();

if (@problems) {
    print "check-bindings-abi: $_\n" for @problems;
    print "check-bindings-abi: " . scalar(@problems) . " difference(s) between $header_path and the bindings\n";
    exit 1;
}
my $fields = 0;
$fields += @{ $h->{structs}{$_} } for keys %{ $h->{structs} };
printf "check-bindings-abi: the Rust and C# bindings agree with %s: %d constants, %d struct sizes, %d structs (%d fields), " .
       "%d functions, %d typedefs, %d opaque types (skipped %s)\n",
       $header_path, scalar(keys %{ $h->{consts} }), scalar(keys %{ $h->{layouts} }), scalar(keys %{ $h->{structs} }), $fields,
       scalar(keys %{ $h->{funcs} }), scalar(keys %{ $h->{typedefs} }), scalar(keys %{ $h->{opaque} }),
       join('; ', @{ $h->{skipped} });

sub where { my ($v, $item) = @_; return "$v->{label} " . ($v->{model}{file}{$item} // $v->{model}{dir}) }

sub check_constants {
    my ($v) = @_;
    my ($have, @out) = ($v->{model}{consts});
    for my $name (sort keys %{ $h->{consts} }) {
        if (!exists $have->{$name}) { push @out, where($v, $name) . ": $name is missing (mfp.h: $h->{consts}{$name})"; next }
        next if !defined $have->{$name} || $have->{$name} == $h->{consts}{$name};
        push @out, where($v, $name) . ": $name is $have->{$name}, mfp.h says $h->{consts}{$name}";
    }
    push @out, map { where($v, $_) . ": $_ is not in mfp.h" } grep { !exists $h->{consts}{$_} && !$h->{layouts}{$_} } sort keys %$have;
    return @out;
}

# A struct size written as where a field ends: the binding's constant ends the same field of the
# same struct (its name for them: the last C# field of a C array), and a Rust one adds that
# field's type's size.
sub check_layouts {
    my ($v) = @_;
    my ($have, @out) = ($v->{model}{layouts});
    for my $name (sort keys %{ $h->{layouts} }) {
        my $want = $h->{layouts}{$name};
        my $got = $have->{$name};
        my $ends = "where $want->{struct}.$want->{field} ends";
        if (!$got && exists $v->{model}{consts}{$name}) { push @out, where($v, $name) . ": $name is a number, mfp.h's is $ends"; next }
        if (!$got) { push @out, where($v, $name) . ": $name is missing (mfp.h: $ends)"; next }
        my $struct = $v->{name_of}->($want->{struct});
        my @parts = grep { $_->[2] eq $want->{field} || $_->[2] =~ /^\Q$want->{field}\E\[/ } $v->{expected_fields}->($want->{struct});
        my $field = @parts ? $parts[-1][0] : $want->{field};
        push @out, where($v, $name) . ": $name is where $got->{struct}.$got->{field} ends, mfp.h's $ends ($struct.$field)"
            if $got->{struct} ne $struct || $got->{field} ne $field;
        push @out, where($v, $name) . ": $name adds the size of $got->{type}, mfp.h's field $want->{field} is " .
                   join(' or ', $v->{accepts}->($want->{type}, 'field'))
            if defined $got->{type} && !grep { $_ eq $got->{type} } $v->{accepts}->($want->{type}, 'field');
    }
    push @out, map { where($v, $_) . ": $_ is not in mfp.h" } grep { !$h->{layouts}{$_} } sort keys %$have;
    return @out;
}

sub check_structs {
    my ($v) = @_;
    my @out;
    for my $c (@{ $h->{struct_order} }) {
        my $actual = $v->{fields_of}->($c);
        my $item = $c . ($v->{name_of}->($c) eq $c ? '' : ' (' . $v->{name_of}->($c) . ')');
        if (!$actual) { push @out, "$v->{label} $v->{model}{dir}: struct $item is missing"; next }
        my $where = "$v->{label} " . $v->{file_of_struct}->($c) . ": $item";
        my @expected = $v->{expected_fields}->($c);
        my %at = map { $actual->[$_][0] => $_ } 0 .. $#$actual;
        my %wanted = map { $_->[0] => 1 } @expected;
        for my $e (@expected) {
            my ($name, $type, $c_name) = @$e;
            my $as = $name eq $c_name ? '' : " ($name)";
            if (!exists $at{$name}) { push @out, "$where: field $c_name$as is missing"; next }
            my $got = $actual->[ $at{$name} ][1];
            push @out, "$where: field $c_name$as is $got, mfp.h's $type wants " . join(' or ', $v->{accepts}->($type, 'field'))
                unless grep { $_ eq $got } $v->{accepts}->($type, 'field');
        }
        push @out, map { "$where: field $_->[0] is not in mfp.h" } grep { !$wanted{ $_->[0] } } @$actual;
        my @order_have = grep { $wanted{$_} } map { $_->[0] } @$actual;
        my @order_want = grep { exists $at{$_} } map { $_->[0] } @expected;
        my ($i) = grep { $order_have[$_] ne $order_want[$_] } 0 .. $#order_want;
        push @out, "$where: fields out of order: field " . ($i + 1) . " is $order_have[$i], mfp.h has $order_want[$i] there"
            if defined $i;
    }
    return @out;
}

sub check_functions {
    my ($v) = @_;
    my ($have, @out) = ($v->{model}{funcs});
    for my $name (@{ $h->{func_order} }) {
        my ($want, $got) = ($h->{funcs}{$name}, $have->{$name});
        if (!$got) { push @out, "$v->{label} $v->{model}{dir}: function $name is missing"; next }
        push @out, map { where($v, $name) . ": $name $_" } signature_problems($v, $want, $got);
    }
    push @out, map { where($v, $_) . ": function $_ is not in mfp.h" } grep { !$h->{funcs}{$_} } sort keys %$have;
    return @out;
}

# A C signature against a binding's (a function, or a callback typedef against its delegate).
sub signature_problems {
    my ($v, $want, $got) = @_;
    my @out;
    my @pw = @{ $want->{params} };
    my @pg = @{ $got->{params} };
    push @out, "has " . @pg . " parameters, mfp.h " . @pw if @pg != @pw;
    for my $i (0 .. ($#pw < $#pg ? $#pw : $#pg)) {
        next if grep { $_ eq $pg[$i] } $v->{accepts}->($pw[$i], 'param');
        push @out, "parameter " . ($i + 1) . " is $pg[$i], mfp.h's $pw[$i] wants " . join(' or ', $v->{accepts}->($pw[$i], 'param'));
    }
    push @out, "returns $got->{ret}, mfp.h's $want->{ret} wants " . join(' or ', $v->{accepts}->($want->{ret}, 'return'))
        unless grep { $_ eq $got->{ret} } $v->{accepts}->($want->{ret}, 'return');
    return @out;
}

# Rust only: its pub types are the typedefs, its opaque structs the opaque types, and it has no
# #[repr(C)] struct the header lacks.
sub check_rust_types {
    my @out;
    for my $t (sort keys %{ $h->{typedefs} }) {
        my $got = $rust->{typedefs}{$t};
        if (!defined $got) { push @out, "Rust $rust_dir: type $t is missing (mfp.h: $h->{typedefs}{$t})"; next }
        push @out, where(\%rust_view, $t) . ": type $t is $got, mfp.h says $h->{typedefs}{$t}" if $got ne $h->{typedefs}{$t};
    }
    push @out, map { "Rust $rust_dir: opaque struct $_ is missing" } grep { !$rust->{opaque}{$_} } sort keys %{ $h->{opaque} };
    push @out, map { where(\%rust_view, $_) . ": type $_ is not in mfp.h" }
               grep { !exists $h->{typedefs}{$_} } sort keys %{ $rust->{typedefs} };
    push @out, map { where(\%rust_view, $_) . ": struct $_ is not in mfp.h" }
               grep { !$h->{structs}{$_} && !$h->{opaque}{$_} } sort keys %{ $rust->{structs} }, keys %{ $rust->{opaque} };
    return @out;
}

# C# only: AbiCheck.cs size-checks every MFP_TYPE_ struct, which is LayoutKind.Sequential; no
# other Sequential struct; a typedef's own C# type (Fixed, Status, RaycastFn) is what it stands for.
sub check_csharp_types {
    my @out;
    for my $id (sort grep { /^MFP_TYPE_/ } keys %{ $h->{consts} }) {
        my $c = 'mfp_' . lc($id =~ s/^MFP_TYPE_//r);
        push @out, "mfp.h ($header_path): $id names no struct $c" unless $h->{structs}{$c};
        push @out, "C# $cs_dir/AbiCheck.cs: no CheckSize for $id ($c)" unless $cs->{abi_names}{$id};
    }
    my %mapped = map { $map->struct_name($_) => $_ } @{ $h->{struct_order} };
    for my $name (sort keys %{ $cs->{structs} }) {
        my $where = where(\%cs_view, $name) . ": struct $name";
        if (!$mapped{$name}) { push @out, "$where is LayoutKind.Sequential but not in mfp.h" if $cs->{structs}{$name}{sequential}; next }
        push @out, "$where ($mapped{$name}) lacks [StructLayout(LayoutKind.Sequential)]" unless $cs->{structs}{$name}{sequential};
    }
    for my $t (sort keys %{ $h->{typedefs} }) {
        my ($under, $own) = ($h->{typedefs}{$t}, Text::pascal($t =~ s/^mfp_//r));
        my $raw = ($map->accepts($under, 'field'))[0];
        if ($under =~ /^fn\(/) {
            my $d = $cs->{delegates}{$own};
            if (!$d) { push @out, "C# $cs_dir: delegate $own for $t is missing"; next }
            push @out, map { where(\%cs_view, $own) . ": delegate $own ($t) $_" } signature_problems(\%cs_view, fn_signature($under), $d);
        } elsif (my $s = $cs->{structs}{$own}) {
            my @types = map { $_->[1] } @{ $s->{fields} };
            push @out, where(\%cs_view, $own) . ": struct $own ($t) holds " . join(', ', @types) . ", not one $raw"
                unless @types == 1 && $types[0] eq $raw;
        } elsif (my $e = $cs->{enums}{$own}) {
            push @out, "C# $cs_dir: enum $own ($t) is $e, not $raw" if $e ne $raw;
        }
    }
    return @out;
}

# C#: an enum of Native.MFP_<WORD>_* constants has every one of them but the _COUNT.
sub check_csharp_enums {
    my @out;
    my $family = sub { $_[0] =~ /^(MFP_[A-Z0-9]+_)/ ? $1 : $_[0] };
    for my $enum (sort keys %{ $cs->{enum_refs} }) {
        my %has = map { $_ => 1 } @{ $cs->{enum_refs}{$enum} };
        my %families = map { $family->($_) => 1 } keys %has;
        push @out, map { where(\%cs_view, $enum) . ": enum $enum lacks $_" }
                   grep { $families{ $family->($_) } && !$has{$_} && !/_COUNT$/ } sort keys %{ $h->{consts} };
    }
    return @out;
}

# C#: each delegate* unmanaged<P..., R> is the signature of one of mfp.h's function-pointer typedefs.
sub check_csharp_fn_pointers {
    my @out;
    my @typedefs = grep { $h->{typedefs}{$_} =~ /^fn\(/ } sort keys %{ $h->{typedefs} };
    for my $p (@{ $cs->{fn_pointers} }) {
        my @types = @{ $p->{types} };
        my $got = { ret => pop(@types), params => \@types };
        next if grep { !signature_problems(\%cs_view, fn_signature($h->{typedefs}{$_}), $got) } @typedefs;
        push @out, "C# $p->{file}: delegate* unmanaged<" . join(', ', @{ $p->{types} }) .
                    "> is none of mfp.h's function-pointer typedefs (" . join(', ', @typedefs) . ")";
    }
    return @out;
}

# "fn(A, B) -> R" -> { ret => R, params => [A, B] }
sub fn_signature {
    my ($params, $ret) = $_[0] =~ /^fn\((.*)\) -> (.*)$/;
    return { ret => $ret, params => [Text::split_top($params, ',')] };
}
