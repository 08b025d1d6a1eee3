# Reads the C# binding, bindings/csharp/Runtime/*.cs, as it is written (CSharpMapping.pm says
# how its names and types stand for mfp.h's):
#   consts    { MFP_X => value }       public const T MFP_X = V; (the C names, in class Native)
#   layouts   { MFP_X => { struct, field } }   public static readonly uint MFP_X = EndOf(typeof(S),
#             "F"); a struct size as where a field ends (a pointer's size is the process's, so
#             such a size cannot be a const)
#   funcs     { mfp_x => { ret, params => [type, ...] } }   [DllImport] static extern
#   structs   { Name => { fields => [ [field, type], ... ], sequential => 0/1 } }, instance
#             fields in order (static and const members are not fields)
#   delegates { Name => { ret, params } }
#   enums     { Name => underlying type }, enum_refs { Name => [the Native.MFP_X its members are] }
#   fn_pointers [ { file, types => [param..., return] } ]   each delegate* unmanaged<...>
#   abi_names { MFP_TYPE_X => Name }   AbiCheck.cs's CheckSize(MFP_TYPE_X, "Name", ...)
# A parameter's type keeps its ref/out/in ("ref LimbDef"); "T *" is written "T*".
package CSharpRuntime;
use strict;
use warnings;
use Text;

sub read {
    my ($dir) = @_;
    my $m = { dir => $dir, consts => {}, layouts => {}, funcs => {}, structs => {}, delegates => {}, enums => {},
              enum_refs => {}, fn_pointers => [], abi_names => {}, file => {}, errors => [] };
    for my $file (sort glob("$dir/*.cs")) {
        my $t = Text::strip_comments(Text::slurp($file));
        $t =~ s/^\s*#[^\n]*//mg;
        while ($t =~ /\bconst\s+\w+\s+(MFP_\w+)\s*=\s*([^;]+);/g) {
            $m->{consts}{$1} = Text::int_value($2);
            $m->{file}{$1} = $file;
            push @{ $m->{errors} }, "$file: $1 = '$2' is not an integer literal" unless defined $m->{consts}{$1};
        }
        while ($t =~ /\bstatic\s+readonly\s+\w+\s+(MFP_\w+)\s*=\s*([^;]+);/g) {
            my ($name, $value) = ($1, $2);
            $m->{file}{$name} = $file;
            if ($value =~ /^EndOf\(\s*typeof\(\s*(\w+)\s*\)\s*,\s*"(\w+)"\s*\)\s*$/) {
                $m->{layouts}{$name} = { struct => $1, field => $2 };
            } else {
                push @{ $m->{errors} }, "$file: $name = '$value' is not EndOf(typeof(Struct), \"Field\")";
            }
        }
        while ($t =~ /\[DllImport\b[^\]]*\]\s*(?:(?:public|internal|private|static|extern|unsafe)\s+)*([\w.*]+)\s+(\w+)\s*\(([^)]*)\)\s*;/g) {
            my ($ret, $name, $params) = ($1, $2, $3);
            $m->{funcs}{$name} = { ret => $ret, params => [param_types($params)] };
            $m->{file}{$name} = $file;
        }
        while ($t =~ /\bdelegate\s+([\w.*]+)\s+(\w+)\s*\(([^)]*)\)\s*;/g) {
            $m->{delegates}{$2} = { ret => $1, params => [param_types($3)] };
            $m->{file}{$2} = $file;
        }
        while ($t =~ /\benum\s+(\w+)\s*(?::\s*(\w+))?\s*\{/g) {
            my ($name, $under, $open) = ($1, $2 // 'int', pos($t) - 1);
            $m->{enums}{$name} = $under;
            $m->{enum_refs}{$name} = [substr($t, $open, Text::block_end($t, $open) - $open) =~ /=\s*Native\.(MFP_\w+)/g];
            $m->{file}{$name} = $file;
        }
        while ($t =~ /\bdelegate\s*\*\s*unmanaged\s*(?:\[[^\]]*\])?\s*<([^>]*)>/g) {
            push @{ $m->{fn_pointers} }, { file => $file, types => [map { s/\s*\*/*/gr } Text::split_top($1, ',')] };
        }
        $m->{abi_names}{$1} = $2 while $t =~ /\bCheckSize\(\s*(MFP_TYPE_\w+)\s*,\s*"(\w+)"/g;
        while ($t =~ /((?:\[[^\]]*\]\s*)*)(?:(?:public|internal|private|readonly|unsafe|partial)\s+)*struct\s+(\w+)[^{;]*\{/g) {
            my ($attributes, $name, $open) = ($1, $2, pos($t) - 1);
            my $body = substr($t, $open + 1, Text::block_end($t, $open) - $open - 1);
            $m->{structs}{$name} = { fields => [fields($body)], sequential => $attributes =~ /LayoutKind\.Sequential/ ? 1 : 0 };
            $m->{file}{$name} = $file;
        }
    }
    return $m;
}

# "ref LimbDef def, IntPtr* characters" -> ("ref LimbDef", "IntPtr*").
sub param_types {
    my ($params) = @_;
    return map {
        my $p = s/\[[^\]]*\]//gr;
        $p =~ s/\s*\*/*/g;
        $p =~ s/\s*\[\s*\]/[]/g;
        $p =~ /^\s*(.*?)\s+\w+\s*$/ ? $1 =~ s/\s+/ /gr : $p;
    } Text::split_top($params, ',');
}

# The instance fields of a struct body: its top-level statements that declare one name
# without static, const, an initialiser, a parameter list or a body.
sub fields {
    my ($body) = @_;
    my $flat = '';
    for (my $i = 0; $i < length $body; $i++) {
        my $ch = substr($body, $i, 1);
        if ($ch eq '{') { $i = Text::block_end($body, $i); $flat .= ' {BODY};'; next }
        $flat .= $ch;
    }
    my @fields;
    for my $statement (map { s/^\s+|\s+$//gr } split /;/, $flat) {
        $statement =~ s/\[[^\]]*\]\s*//g if $statement =~ /^\s*\[/;
        next if $statement =~ /\b(?:static|const)\b|[=({]/;
        next unless $statement =~ /^(?:(?:public|private|internal|protected|readonly|unsafe|volatile)\s+)*([\w.]+\s*\**)\s+(\w+)$/;
        push @fields, [$2, $1 =~ s/\s+//gr];
    }
    return @fields;
}

1;
